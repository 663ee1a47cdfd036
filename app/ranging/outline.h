// SPDX-License-Identifier: Apache-2.0
// A target's outline in the plane of the target: the robot paper's polygon (convex hull,
// near-corner merge, alignment) and a disc's circle, and from them the object's size.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include <opencv2/core/types.hpp>

#include "app/vision/target.h"

namespace rangefinder::ranging {

class CameraIntrinsics;

// Least-squares circle through points (Kasa's algebraic fit): its centre, radius and the RMS
// distance of the points from it. nullopt for fewer than three points or collinear ones.
struct Circle {
    cv::Point2d centre;
    double radius = 0;
    double rmsResidual = 0;
};
std::optional<Circle> fitCircle(std::span<const cv::Point2d> points);

// A least-squares conic a x^2 + b xy + c y^2 + d x + e y + f = 0 through points, normalized
// by a + c = 1 (fine for the near-circular images of a disc; invariant to rotations), as the
// symmetric matrix C with (x, y, 1) C (x, y, 1)^T = 0. nullopt for fewer than five points.
std::optional<cv::Matx33d> fitConic(std::span<const cv::Point2d> points);

// The image of a disc's centre, from the conic its edge images to and the plane's vanishing
// line (homogeneous, l . (x, y, 1) = 0): the pole of that line. For a disc facing the camera
// (the line at infinity, (0, 0, 1)) it is the ellipse's centre; for a tilted one it is not,
// and the difference is (R / Z)^2 tan(tilt), 0.4 px at 25 cm for 1.2 degrees.
std::optional<cv::Point2d> projectedCentre(const cv::Matx33d& conic, const cv::Vec3d& line);

// The convex hull, counter-clockwise in a y-up frame (Andrew's monotone chain: Graham's scan
// with the points sorted by x instead of by angle); collinear points are dropped.
std::vector<cv::Point2d> convexHull(std::span<const cv::Point2d> points);

// The area centroid of a simple polygon (the vertex mean when it has no area).
cv::Point2d polygonCentroid(std::span<const cv::Point2d> vertices);

// The corner-merge distance of the paper's eq. 1: t = sqrt(max(h) * max(w)) / 15, h and w the
// point set's height and width.
double mergeDistance(std::span<const cv::Point2d> points);

// The paper's shape (section III.A.3-4) of a point set: the convex hull (Graham scan), then
// near corners merged into their average (within t, walking the hull once), then points that
// lie within t of the line through their neighbours removed (alignment), until none is.
// Counter-clockwise vertices; empty for fewer than three points.
std::vector<cv::Point2d> paperPolygon(std::span<const cv::Point2d> points, double t);

// The paper's averaging leaves each vertex inside the true corner (its systematic "method
// error", Table I reads 1-5 % small). This moves every vertex to the intersection of
// straight lines fitted to the points along its two sides (away from the corners); a point
// belongs to a side it is near and whose outward normal its own edge normal (when `normals`
// has one per point) roughly agrees with. The vertices keep their number and order.
std::vector<cv::Point2d> refineVertices(std::span<const cv::Point2d> polygon,
                                        std::span<const cv::Point2d> points,
                                        std::span<const cv::Point2d> normals, double t);

// The paper's polygon with the merge distance of eq. 1, refined (refineVertices). `normals`
// are the points' edge normals (outward), or empty.
std::vector<cv::Point2d> outlinePolygon(std::span<const cv::Point2d> points,
                                        std::span<const cv::Point2d> normals);

// A blob's edge normals as doubles (the image's; undistortion hardly turns them).
std::vector<cv::Point2d> edgeNormals(const vision::Blob& blob);

enum class ShapeKind { Disc, Polygon };

struct ObjectSize {
    ShapeKind shape = ShapeKind::Disc;
    double widthCm = 0, heightCm = 0;    // a disc's diameter twice; a polygon's extent in x, y
    std::vector<cv::Point2d> verticesCm; // a polygon's corners about its centre (x right, y down)
};

// The size of the target seen as `blob` by a camera with `intrinsics`, at `distanceCm` (the
// depth of a target facing the rig): its sub-pixel edge is undistorted, then a disc (a blob
// that passed the roundness check) is fitted with a circle and anything else with the paper's
// polygon and refined vertices. nullopt without an edge.
std::optional<ObjectSize> objectSize(const vision::Blob& blob, const CameraIntrinsics& intrinsics,
                                     double distanceCm);

} // namespace rangefinder::ranging
