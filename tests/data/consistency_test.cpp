// SPDX-License-Identifier: Apache-2.0
// Issue 14's damaged JPEG against the consistency rule: what OpenCV's decoder made of a frame
// with a piece of its data cut out is never measured ok at a wrong distance.
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "app/ranging/area_cubic_model.h"
#include "app/ranging/pair_meter.h"
#include "drivers/camera/dataset.h"
#include "drivers/camera/image_file.h"
#include "tests/data/data_support.h"
#include "tests/unit/support/image_bytes.h"

namespace rangefinder::datatest {
namespace {

test::Bytes bytesOf(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Damaged {
    std::size_t pairs = 0, ok = 0, okOff = 0; // okOff: ok but more than 1.5 % off
    std::size_t inconsistent = 0;
};

// Every exp2 pair with `cut` bytes cut out of the middle of its left JPEG's scan data, decoded
// as the loader before issue 14 did (cv::imdecode fills what is missing with junk).
Damaged measureDamaged(const ranging::DistanceModel& model, std::size_t cut) {
    auto dataset = drivers::readManifest(dataDir("exp2"));
    EXPECT_TRUE(dataset) << (dataset ? "" : dataset.error());
    Damaged d;
    ranging::PairMeter meter(model);
    for (const drivers::DatasetRow& row :
         dataset ? dataset->rows : std::vector<drivers::DatasetRow>{}) {
        const cv::Mat left = cv::imdecode(
            test::withDataCutOut(bytesOf(dataset->leftPath(row)), cut), cv::IMREAD_COLOR);
        auto right = drivers::loadImage(dataset->rightPath(row));
        if (left.empty() || !right)
            continue;
        const ranging::PairReading p = meter.measure(left, *right);
        ++d.pairs;
        d.inconsistent += p.status == ranging::Status::Inconsistent ? 1 : 0;
        if (p.status != ranging::Status::Ok)
            continue;
        ++d.ok;
        if (std::abs(ranging::errorPercent(*p.distanceCm, *row.actualCm)) > 1.5)
            ++d.okOff;
    }
    std::cout << "cut " << cut << " bytes: " << d.pairs << " pairs, " << d.ok << " ok (" << d.okOff
              << " more than 1.5 % off), " << d.inconsistent << " inconsistent\n";
    return d;
}

TEST(ADamagedJpeg, IsNeverMeasuredOkAtAWrongDistance) {
    const ranging::AreaCubicModel gated;
    const ranging::AreaCubicModel ungated(
        ranging::kThesisCubic, {}, "thesis_cubic", ranging::AreaSource::Centre,
        ranging::kThesisRelativeUncertainty, ranging::ConsistencyRule{1e9});
    std::size_t offWithoutTheRule = 0;
    for (const std::size_t cut : {200u, 800u, 3000u}) {
        SCOPED_TRACE(cut);
        offWithoutTheRule += measureDamaged(ungated, cut).okOff;
        const Damaged d = measureDamaged(gated, cut);
        EXPECT_GT(d.pairs, 0u);
        EXPECT_EQ(d.okOff, 0u);
    }
    // The case exists in these frames: without the rule, some were ok and wrong.
    EXPECT_GT(offWithoutTheRule, 0u);
}

} // namespace
} // namespace rangefinder::datatest
