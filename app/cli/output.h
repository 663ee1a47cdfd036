// SPDX-License-Identifier: Apache-2.0
// How readings are written: JSON objects of the contract, text lines, the thesis' table.
#pragma once

#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/ranging/reading.h"

namespace rangefinder::cli {

using Json = nlohmann::ordered_json;

// x written with `decimals` places ("%.*f").
std::string fixed(double x, int decimals);

// x rounded to `decimals` places, so JSON shows 32.581 rather than 32.58123456789.
double rounded(double x, int decimals);

// {"area","cx","cy","status"} of one side; cx and cy are null without a blob.
Json sideJson(const vision::Detection& side);

// The contract's object for one pair: status, distance_cm, area_mean, left, right and,
// with an actual distance, actual_cm and error_pct.
Json pairJson(const ranging::PairReading& pair, std::optional<double> actualCm);

// One line a person reads: "32.58 cm  ok  (left 13466 px, right 13466 px)".
std::string pairText(const ranging::PairReading& pair, std::optional<double> actualCm);

// A measured row of a dataset, as the table and summary need it.
struct Row {
    std::optional<double> actualCm;
    ranging::PairReading pair;
    std::optional<double> actualWidthCm; // the manifest's width_cm column, when it has one
};

// One line of the thesis' tables: the repeats at one actual distance (Tables 4.1-4.3 average
// the areas over the repeats, Table 4.4 asks the model about the mean pair, 4.5 its error).
struct TableRow {
    std::optional<double> actualCm;
    std::size_t pairs = 0;    // rows in the group
    std::size_t measured = 0; // of them, rows both cameras measured (with a distance)
    double leftArea = 0, rightArea = 0, meanArea = 0; // means over the measured rows
    std::optional<double> distanceCm;                 // the model's distance of the mean pair
    std::optional<double> errorPct;                   // signed, of distanceCm against actualCm
    std::optional<double> standardErrorCm;            // s/sqrt(n) of the per-pair distances, n >= 2
    ranging::Status status = ranging::Status::NoTarget;
};

// Rows with an actual distance are grouped by it, ascending; a row without one stays alone
// (two unknown distances are not the same distance).
std::vector<TableRow> tableRows(std::span<const Row> rows, const ranging::DistanceModel& model);

// The largest and the mean |error| over the table's rows that have one.
struct TableError {
    std::size_t rows = 0;
    double maxPct = 0, meanPct = 0;
    std::optional<double> worstActualCm;
};
TableError tableError(std::span<const TableRow> table);

// The thesis' tables 4.1-4.5 side by side: actual, left area, right area, mean area, distance,
// error %, s/sqrt(n), measured/pairs and status; then a line with the largest and mean |error|.
void writeTable(std::ostream& out, std::span<const Row> rows, const ranging::DistanceModel& model);

// One line of the robot paper's Table I: the object's width over the repeats at one distance.
struct SizeRow {
    std::optional<double> actualCm;
    std::size_t pairs = 0;    // rows in the group
    ranging::Summary widthMm; // over the rows with a size (eq. 2-4)
    double sumSquaresMm2 = 0; // sum of (x_k - mean)^2, the paper's third column
    ranging::Summary heightMm;
    std::optional<double> actualWidthMm;
    std::optional<double> errorPct; // of the mean width, when the manifest has width_cm
};
std::vector<SizeRow> sizeRows(std::span<const Row> rows);

// Table I's layout: d (m), mean (mm), sum of squares, s_x = s/sqrt(n), 3 s_x, x +- s_x; then
// the height as mean +- s_x, n, and the error of the mean width against width_cm.
void writeSizeTable(std::ostream& out, std::span<const Row> rows);

// The dataset summary: {"summary":{"count","ok","max_error_pct","mean_error_pct"}}; the
// error figures are of |error| over the rows with both a distance and an actual distance
// (null when there are none).
Json summaryJson(std::span<const Row> rows);

} // namespace rangefinder::cli
