// SPDX-License-Identifier: Apache-2.0
// The 8-connected components of a bit mask by run-length union-find, as OpenCV reports them.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "app/vision/bit_mask.h"

namespace rangefinder::vision {

// One component as connectedComponentsWithStats gives it: pixel count, centroid (the sum of
// the x and of the y over the pixels, each divided by the count) and bounding box.
struct ComponentStats {
    int area = 0;
    cv::Point2d centroid;
    cv::Rect box;
};

// The pixels of the components of one frame, for what needs more than their statistics.
class ComponentImage {
public:
    virtual ~ComponentImage() = default;
    // `mask` becomes roi.size(), CV_8U: 255 on the pixels of component `index`, 0 elsewhere.
    virtual void draw(int index, cv::Rect roi, cv::Mat& mask) const = 0;
};

// Labels a BitMask: finds the runs of set pixels of each row, unites the runs that touch
// (8-connected: they overlap or meet at a corner) and sums each component over its runs.
// The components come in the order of OpenCV's labels: Spaghetti (CCL_DEFAULT) scans the
// image in 2 x 2 blocks, so a component's label follows from the first block, in raster
// order, that holds one of its pixels. Keeps its buffers between frames.
class ComponentLabeller final : public ComponentImage {
public:
    void label(const BitMask& mask);
    std::span<const ComponentStats> components() const { return stats_; }
    void draw(int index, cv::Rect roi, cv::Mat& mask) const override;

private:
    struct Run {
        int y, x0, x1; // row y, columns [x0, x1)
    };
    struct Sums {
        std::uint64_t area = 0, x = 0, y = 0, firstBlock = UINT64_MAX;
        int left = INT32_MAX, top = INT32_MAX, right = -1, bottom = -1;
    };
    void findRuns(const BitMask& mask);
    void uniteRows(int previousBegin, int previousEnd, int begin, int end);
    int root(int run);
    void summarise(int blocksPerRow);

    std::vector<Run> runs_;
    std::vector<int> parent_;    // union-find over runs
    std::vector<int> rowBegin_;  // the first run of each row, and one past the last row
    std::vector<int> component_; // of each run, its index in stats_
    std::vector<Sums> sums_;     // per root run, then per component in label order
    std::vector<int> order_;     // root runs sorted by their first block
    std::vector<ComponentStats> stats_;
};

} // namespace rangefinder::vision
