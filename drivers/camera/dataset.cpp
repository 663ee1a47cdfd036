// SPDX-License-Identifier: Apache-2.0
// Manifest parsing and writing for recorded-frame datasets (images: image_file.h).
#include "drivers/camera/dataset.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>

#include <fcntl.h>
#include <unistd.h>

#include "base/core/errno_text.h"
#include "base/core/regular_file.h"
#include "drivers/camera/image_file.h"

namespace rangefinder::drivers {
namespace {

std::string quote(const std::filesystem::path& p) {
    return p.string();
}

std::optional<double> parseNumber(const std::string& text) {
    // from_chars accepts no leading spaces or '+'; manifests may have them.
    auto b = text.find_first_not_of(" \t");
    auto e = text.find_last_not_of(" \t\r");
    if (b == std::string::npos)
        return std::nullopt;
    std::string_view s(text.data() + b, e - b + 1);
    if (!s.empty() && s.front() == '+')
        s.remove_prefix(1);
    double value = 0;
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || ptr != s.data() + s.size())
        return std::nullopt;
    return value;
}

std::string trim(const std::string& s) {
    auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos)
        return {};
    auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

// What is wrong with a header line: old Mac line ends (CR only: the whole file reads as one
// line), or a column named twice (the second would never be checked).
std::optional<std::string> headerError(const std::string& line,
                                       const std::vector<std::string>& columns) {
    if (const auto cr = line.find('\r'); cr != std::string::npos && cr + 1 < line.size())
        return "lines end in CR only (old Mac line ends); save it with LF or CRLF line ends";
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (std::find(columns.begin() + static_cast<std::ptrdiff_t>(i) + 1, columns.end(),
                      columns[i]) != columns.end())
            return "column '" + columns[i] + "' appears twice in the header";
    return std::nullopt;
}

} // namespace

std::optional<std::vector<std::string>> splitCsvLine(const std::string& line) {
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                fields.back() += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                fields.back() += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            fields.emplace_back();
        } else if (c != '\r') {
            fields.back() += c;
        }
    }
    if (quoted)
        return std::nullopt;
    return fields;
}

tl::expected<Dataset, std::string> readManifest(const std::filesystem::path& dir) {
    const std::filesystem::path manifest = dir / "manifest.csv";
    const std::string where = quote(manifest);
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
        return tl::unexpected(quote(dir) + ": not a dataset folder (no such directory)");
    if (auto why = core::notRegularFile(manifest))
        return tl::unexpected(where + ": " + *why);
    std::ifstream in(manifest);
    if (!in)
        return tl::unexpected(where + ": cannot open: " + core::errnoText(errno));
    return parseManifest(in, dir);
}

tl::expected<Dataset, std::string> parseManifest(std::istream& in,
                                                 const std::filesystem::path& dir) {
    Dataset ds;
    ds.dir = dir;
    ds.manifest = dir / "manifest.csv";
    const std::string where = quote(ds.manifest);
    std::string line;
    int lineNo = 0;
    auto fail = [&](const std::string& what) {
        return tl::unexpected(where + ":" + std::to_string(lineNo) + ": " + what);
    };
    if (!std::getline(in, line))
        return tl::unexpected(where + ":1: empty manifest (no header line)");
    ++lineNo;
    if (line.size() >= 3 && line.compare(0, 3, "\xEF\xBB\xBF") == 0)
        line.erase(0, 3); // a byte-order mark from a spreadsheet
    auto header = splitCsvLine(line);
    if (!header)
        return fail("unterminated quote in header");
    for (auto& h : *header)
        h = trim(h);
    if (auto why = headerError(line, *header))
        return fail(*why);
    ds.columns = *header;
    auto column = [&](const std::string& name) -> int {
        auto it = std::find(ds.columns.begin(), ds.columns.end(), name);
        return it == ds.columns.end() ? -1 : static_cast<int>(it - ds.columns.begin());
    };
    const int leftCol = column("left"), rightCol = column("right"), actualCol = column("actual_cm");
    if (leftCol < 0)
        return fail("missing column 'left' in header (need left,right[,actual_cm])");
    if (rightCol < 0)
        return fail("missing column 'right' in header (need left,right[,actual_cm])");

    while (std::getline(in, line)) {
        ++lineNo;
        if (trim(line).empty())
            continue;
        auto fields = splitCsvLine(line);
        if (!fields)
            return fail("unterminated quote");
        if (fields->size() != ds.columns.size())
            return fail("expected " + std::to_string(ds.columns.size()) + " fields, found " +
                        std::to_string(fields->size()));
        DatasetRow row;
        row.line = lineNo;
        row.left = trim((*fields)[leftCol]);
        row.right = trim((*fields)[rightCol]);
        if (row.left.empty())
            return fail("empty 'left' path");
        if (row.right.empty())
            return fail("empty 'right' path");
        if ((row.left + row.right).find('\0') != std::string::npos)
            return fail("a NUL byte in a path");
        if (actualCol >= 0) {
            const std::string cell = trim((*fields)[actualCol]);
            if (!cell.empty()) {
                auto value = parseNumber(cell);
                if (!value)
                    return fail("actual_cm '" + cell + "' is not a number");
                if (!std::isfinite(*value) || *value <= 0)
                    return fail("actual_cm '" + cell + "' must be a positive distance");
                if (*value < kMinActualCm || *value > kMaxActualCm)
                    return fail("actual_cm '" + cell + "' is outside " +
                                std::to_string(int(kMinActualCm)) + "-" +
                                std::to_string(int(kMaxActualCm)) + " cm");
                row.actualCm = *value;
            }
        }
        for (std::size_t i = 0; i < ds.columns.size(); ++i)
            if (static_cast<int>(i) != leftCol && static_cast<int>(i) != rightCol &&
                static_cast<int>(i) != actualCol)
                row.extra[ds.columns[i]] = (*fields)[i];
        ds.rows.push_back(std::move(row));
    }
    if (in.bad())
        return tl::unexpected(where + ": read error: " + core::errnoText(errno));
    return ds;
}

namespace {

std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos)
        return text;
    std::string q = "\"";
    for (const char c : text)
        q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

bool syncFile(const std::filesystem::path& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return false;
    const bool ok = ::fsync(fd) == 0;
    ::close(fd);
    return ok;
}

} // namespace

tl::expected<DatasetWriter, std::string> DatasetWriter::open(const std::filesystem::path& dir,
                                                             std::vector<std::string> extra) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec)
        return tl::unexpected(dir.string() + ": cannot create: " + ec.message());
    std::string header = "left,right,actual_cm";
    for (const auto& e : extra)
        header += "," + csvField(e);
    const auto manifest = dir / "manifest.csv";
    if (!std::filesystem::exists(manifest)) {
        std::ofstream out(manifest);
        out << header << "\n";
        if (!out.flush())
            return tl::unexpected(manifest.string() + ": cannot write: " + core::errnoText(errno));
        return DatasetWriter(dir, std::move(extra), 1);
    }
    auto existing = readManifest(dir);
    if (!existing)
        return tl::unexpected(existing.error());
    std::vector<std::string> want{"left", "right", "actual_cm"};
    want.insert(want.end(), extra.begin(), extra.end());
    if (existing->columns != want)
        return tl::unexpected(manifest.string() + ":1: header is not '" + header +
                              "': record into a new folder");
    return DatasetWriter(dir, std::move(extra), static_cast<int>(existing->rows.size()) + 1);
}

tl::expected<std::filesystem::path, std::string>
DatasetWriter::add(const cv::Mat& left, const cv::Mat& right, std::optional<double> actualCm,
                   const std::vector<std::string>& extra) {
    char name[32];
    std::snprintf(name, sizeof name, "%06d.png", next_);
    const std::string leftName = std::string("left_") + name;
    const std::string rightName = std::string("right_") + name;
    for (const auto& [file, image] : {std::pair{leftName, &left}, std::pair{rightName, &right}}) {
        const auto path = dir_ / file;
        if (auto written = writePng(path, *image); !written)
            return tl::unexpected(written.error());
        if (!syncFile(path))
            return tl::unexpected(path.string() + ": fsync: " + core::errnoText(errno));
    }
    std::string row = leftName + "," + rightName + ",";
    if (actualCm) {
        char num[32];
        std::snprintf(num, sizeof num, "%g", *actualCm);
        row += num;
    }
    for (std::size_t i = 0; i < extra_.size(); ++i)
        row += "," + (i < extra.size() ? csvField(extra[i]) : std::string());
    const auto manifest = dir_ / "manifest.csv";
    {
        std::ofstream out(manifest, std::ios::app);
        out << row << "\n";
        if (!out.flush())
            return tl::unexpected(manifest.string() + ": cannot append: " + core::errnoText(errno));
    }
    if (!syncFile(manifest))
        return tl::unexpected(manifest.string() + ": fsync: " + core::errnoText(errno));
    ++next_;
    return dir_ / leftName;
}

} // namespace rangefinder::drivers
