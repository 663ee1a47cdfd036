// SPDX-License-Identifier: Apache-2.0
// The field-by-field comparison of two detections, exact (doubles by their bits).
#include "tests/unit/support/detection_diff.h"

#include <sstream>

#include <opencv2/core.hpp>

namespace rangefinder::test {
namespace {

class Diff {
public:
    template <class T> void field(const char* name, const T& a, const T& b) {
        if (a == b || ++count_ > 4)
            return;
        out_.precision(17);
        out_ << (count_ > 1 ? "; " : "") << name << " " << a << " != " << b;
    }
    template <class T>
    void points(const char* name, const std::vector<T>& a, const std::vector<T>& b) {
        field((std::string(name) + ".size").c_str(), a.size(), b.size());
        for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
            if (a[i] != b[i]) {
                field((std::string(name) + "[" + std::to_string(i) + "]").c_str(), a[i], b[i]);
                return;
            }
    }
    std::string str() const { return out_.str(); }

private:
    std::ostringstream out_;
    int count_ = 0;
};

} // namespace

std::string differences(const vision::Detection& fused, const vision::Detection& reference) {
    Diff d;
    d.field("status", vision::toString(fused.status), vision::toString(reference.status));
    d.field("candidates", fused.candidates, reference.candidates);
    d.field("has blob", fused.blob.has_value(), reference.blob.has_value());
    if (fused.blob && reference.blob) {
        const vision::Blob &a = *fused.blob, &b = *reference.blob;
        d.field("area", a.area, b.area);
        d.field("centroid.x", a.centroid.x, b.centroid.x);
        d.field("centroid.y", a.centroid.y, b.centroid.y);
        d.field("box", a.box, b.box);
        d.field("touchesBorder", a.touchesBorder, b.touchesBorder);
        d.field("roundness", a.roundness, b.roundness);
        d.field("round", a.round, b.round);
        d.points("outline", a.outline, b.outline);
        d.points("edge", a.edge, b.edge);
        d.points("edgeNormals", a.edgeNormals, b.edgeNormals);
        d.field("edgeClippedShare", a.edgeClippedShare, b.edgeClippedShare);
    }
    return d.str();
}

} // namespace rangefinder::test
