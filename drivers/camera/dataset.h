// SPDX-License-Identifier: Apache-2.0
// The recorded-frame dataset format (CONTRIBUTING.md): a folder with manifest.csv and its images.
#pragma once

#include <filesystem>
#include <istream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <tl/expected.hpp>

namespace rangefinder::drivers {

struct DatasetRow {
    int line = 0;     // line number in manifest.csv (the header is line 1)
    std::string left; // as written, relative to the dataset folder
    std::string right;
    std::optional<double> actualCm;           // empty cell or no column: unknown
    std::map<std::string, std::string> extra; // any further columns, by header name
};

struct Dataset {
    std::filesystem::path dir;
    std::filesystem::path manifest; // dir / "manifest.csv"
    std::vector<std::string> columns;
    std::vector<DatasetRow> rows;

    std::filesystem::path leftPath(const DatasetRow& row) const { return dir / row.left; }
    std::filesystem::path rightPath(const DatasetRow& row) const { return dir / row.right; }
};

// The physical range of a manifest's actual_cm: 1 cm to 100 m.
inline constexpr double kMinActualCm = 1, kMaxActualCm = 10000;

// Reads and checks the whole manifest: header with `left` and `right` (and optionally
// `actual_cm`; more columns allowed, none twice), LF or CRLF line ends (not CR only), every
// row with as many fields as the header, non-empty paths without a NUL byte, an actual_cm in
// [kMinActualCm, kMaxActualCm] or an empty cell. Fields may be quoted as in RFC 4180. A
// manifest that is a FIFO or device is refused unopened. An error names the manifest and the
// line: "DIR/manifest.csv:7: ...". A header without rows is a dataset of no pairs (a
// recording just begun); measuring one is refused by its callers.
tl::expected<Dataset, std::string> readManifest(const std::filesystem::path& dir);
// The same checks on a manifest's text already opened (the seam of tests/fuzz); messages name
// DIR/manifest.csv.
tl::expected<Dataset, std::string> parseManifest(std::istream& in,
                                                 const std::filesystem::path& dir);

// Adds frame pairs to a dataset folder: PNGs (writePng, image_file.h) named left_000001.png /
// right_000001.png and a row each in manifest.csv (header `left,right,actual_cm` plus the extra
// columns), so recordings from the device are test data like the bundled ones. Each row is flushed
// and fsync'd with its images before add() returns: a power cut loses at most the pair being
// written.
class DatasetWriter {
public:
    // Creates the folder and its manifest, or continues an existing dataset whose header is
    // exactly left,right,actual_cm followed by `extra`.
    static tl::expected<DatasetWriter, std::string> open(const std::filesystem::path& dir,
                                                         std::vector<std::string> extra = {});

    tl::expected<std::filesystem::path, std::string>
    add(const cv::Mat& left, const cv::Mat& right, std::optional<double> actualCm,
        const std::vector<std::string>& extra = {});

    const std::filesystem::path& dir() const { return dir_; }
    int rows() const { return next_ - 1; }

private:
    DatasetWriter(std::filesystem::path dir, std::vector<std::string> extra, int next)
        : dir_(std::move(dir)), extra_(std::move(extra)), next_(next) {}

    std::filesystem::path dir_;
    std::vector<std::string> extra_;
    int next_ = 1;
};

// Splits one CSV line into fields (RFC 4180 quotes, "" inside quotes is a quote).
// nullopt on an unterminated quote.
std::optional<std::vector<std::string>> splitCsvLine(const std::string& line);

} // namespace rangefinder::drivers
