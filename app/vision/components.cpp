// SPDX-License-Identifier: Apache-2.0
// Run-length labelling (the CMVision way): runs per row, union-find across rows, sums per run.
#include "app/vision/components.h"

#include <algorithm>
#include <numeric>

namespace rangefinder::vision {

void ComponentLabeller::label(const BitMask& mask) {
    findRuns(mask);
    parent_.resize(runs_.size());
    std::iota(parent_.begin(), parent_.end(), 0);
    for (int y = 1; y < mask.height(); ++y)
        uniteRows(rowBegin_[y - 1], rowBegin_[y], rowBegin_[y], rowBegin_[y + 1]);
    summarise((mask.width() + 1) / 2);
}

void ComponentLabeller::findRuns(const BitMask& mask) {
    runs_.clear();
    rowBegin_.resize(std::size_t(mask.height()) + 1);
    for (int y = 0; y < mask.height(); ++y) {
        rowBegin_[y] = int(runs_.size());
        forEachRun(mask.row(y), mask.words(), mask.width(), [&](int from, int to) {
            runs_.push_back({y, from, to});
        });
    }
    rowBegin_[mask.height()] = int(runs_.size());
}

int ComponentLabeller::root(int run) {
    while (parent_[run] != run) {
        parent_[run] = parent_[parent_[run]]; // path halving
        run = parent_[run];
    }
    return run;
}

void ComponentLabeller::uniteRows(int previousBegin, int previousEnd, int begin, int end) {
    int p = previousBegin;
    for (int c = begin; c < end; ++c) {
        // Runs above that end left of this run's left neighbour touch no later run either.
        while (p < previousEnd && runs_[p].x1 < runs_[c].x0)
            ++p;
        for (int q = p; q < previousEnd && runs_[q].x0 <= runs_[c].x1; ++q) {
            const int a = root(c), b = root(q);
            if (a != b)
                parent_[std::max(a, b)] = std::min(a, b);
        }
    }
}

void ComponentLabeller::summarise(int blocksPerRow) {
    sums_.assign(runs_.size(), Sums{});
    component_.resize(runs_.size());
    order_.clear();
    for (int i = 0; i < int(runs_.size()); ++i) {
        const Run& r = runs_[i];
        const int top = root(i);
        component_[i] = top;
        if (top == i)
            order_.push_back(i);
        Sums& s = sums_[top];
        const auto n = std::uint64_t(r.x1 - r.x0);
        s.area += n;
        s.x += std::uint64_t(r.x0 + r.x1 - 1) * n / 2;
        s.y += std::uint64_t(r.y) * n;
        s.firstBlock = std::min(s.firstBlock, std::uint64_t(r.y / 2) * std::uint64_t(blocksPerRow) +
                                                  std::uint64_t(r.x0 / 2));
        s.left = std::min(s.left, r.x0);
        s.right = std::max(s.right, r.x1 - 1);
        s.top = std::min(s.top, r.y);
        s.bottom = std::max(s.bottom, r.y);
    }
    std::sort(order_.begin(), order_.end(),
              [&](int a, int b) { return sums_[a].firstBlock < sums_[b].firstBlock; });
    stats_.resize(order_.size());
    for (int k = 0; k < int(order_.size()); ++k) {
        const Sums& s = sums_[order_[k]];
        const auto area = double(s.area);
        stats_[k] = {int(s.area),
                     {double(s.x) / area, double(s.y) / area},
                     {s.left, s.top, s.right - s.left + 1, s.bottom - s.top + 1}};
        parent_[order_[k]] = k; // the root's component index, read below
    }
    for (int& c : component_)
        c = parent_[c];
}

void ComponentLabeller::draw(int index, cv::Rect roi, cv::Mat& mask) const {
    mask.create(roi.size(), CV_8U);
    mask.setTo(0);
    for (int y = roi.y; y < roi.y + roi.height; ++y) {
        auto* m = mask.ptr<std::uint8_t>(y - roi.y);
        for (int i = rowBegin_[y]; i < rowBegin_[y + 1]; ++i) {
            if (component_[i] != index)
                continue;
            const int x0 = std::max(runs_[i].x0, roi.x), x1 = std::min(runs_[i].x1, roi.br().x);
            if (x0 < x1)
                std::fill(m + x0 - roi.x, m + x1 - roi.x, 255);
        }
    }
}

} // namespace rangefinder::vision
