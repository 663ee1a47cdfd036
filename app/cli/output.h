// How readings are written: JSON objects of the contract, text lines, the thesis' table.
#pragma once

#include <optional>
#include <ostream>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "app/ranging/reading.h"

namespace rangefinder::cli {

using Json = nlohmann::ordered_json;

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
};

// The thesis' tables (4.1-4.10 side by side): rows grouped by actual distance, the areas
// averaged over the repeats, the distance of the mean area, its error, the spread of the
// per-pair distances (s/sqrt(n)) and the count.
void writeTable(std::ostream& out, std::span<const Row> rows, const ranging::DistanceModel& model);

// The dataset summary: {"summary":{"count","ok","max_error_pct","mean_error_pct"}}; the
// error figures are of |error| over the rows with both a distance and an actual distance
// (null when there are none).
Json summaryJson(std::span<const Row> rows);

} // namespace rangefinder::cli
