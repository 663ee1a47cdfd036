// SPDX-License-Identifier: Apache-2.0
// rig_frame_convert: turns recorded frames (a dataset's left or right images, or PNG/JPEG
// files) into the raw YUYV frames rig_frame_feeder writes to a vivid output node.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "drivers/camera/dataset.h"
#include "drivers/camera/image_file.h"

namespace {

std::uint8_t clamp8(int v) {
    return static_cast<std::uint8_t>(std::clamp(v, 0, 255));
}

// BGR to packed YUYV with the BT.601 limited-range coefficients, the inverse of what
// OpenCV's COLOR_YUV2BGR_YUYV decodes; each pair of pixels shares the mean of its chroma.
// OpenCV has no BGR->YUYV conversion, hence this loop.
std::vector<std::uint8_t> toYuyv(const cv::Mat& bgr) {
    std::vector<std::uint8_t> out(static_cast<std::size_t>(bgr.cols) * bgr.rows * 2);
    std::size_t o = 0;
    for (int y = 0; y < bgr.rows; ++y) {
        const auto* row = bgr.ptr<cv::Vec3b>(y);
        for (int x = 0; x + 1 < bgr.cols; x += 2) {
            int u = 0;
            int v = 0;
            std::uint8_t luma[2];
            for (int k = 0; k < 2; ++k) {
                const int b = row[x + k][0];
                const int g = row[x + k][1];
                const int r = row[x + k][2];
                luma[k] = clamp8(((66 * r + 129 * g + 25 * b + 128) >> 8) + 16);
                u += ((-38 * r - 74 * g + 112 * b + 128) >> 8) + 128;
                v += ((112 * r - 94 * g - 18 * b + 128) >> 8) + 128;
            }
            out[o++] = luma[0];
            out[o++] = clamp8((u + 1) / 2);
            out[o++] = luma[1];
            out[o++] = clamp8((v + 1) / 2);
        }
    }
    return out;
}

} // namespace

int main(int argc, char** argv) {
    std::string out;
    std::string dataset;
    std::string side = "left";
    std::vector<std::string> images;
    int width = 640;
    int height = 480;
    CLI::App app{"Writes OUT/frame-NNNN.yuyv (YUYV 4:2:2, BT.601 limited range) from images."};
    app.add_option("--out", out, "folder for the frames")->required();
    app.add_option("--dataset", dataset, "dataset folder (manifest.csv)");
    app.add_option("--side", side, "which images of the dataset")
        ->check(CLI::IsMember({"left", "right"}));
    app.add_option("--width", width, "the size every frame must have");
    app.add_option("--height", height);
    app.add_option("images", images, "PNG or JPEG files, after the dataset's");
    CLI11_PARSE(app, argc, argv);

    std::vector<std::filesystem::path> paths;
    if (!dataset.empty()) {
        auto ds = rangefinder::drivers::readManifest(dataset);
        if (!ds) {
            std::fprintf(stderr, "rig_frame_convert: %s\n", ds.error().c_str());
            return 2;
        }
        for (const auto& row : ds->rows)
            paths.push_back(side == "right" ? ds->rightPath(row) : ds->leftPath(row));
    }
    paths.insert(paths.end(), images.begin(), images.end());
    if (paths.empty()) {
        std::fprintf(stderr, "rig_frame_convert: no frames (give images or --dataset)\n");
        return 2;
    }
    std::filesystem::create_directories(out);
    for (std::size_t i = 0; i < paths.size(); ++i) {
        auto img = rangefinder::drivers::loadImage(paths[i]);
        if (!img) {
            std::fprintf(stderr, "rig_frame_convert: %s\n", img.error().c_str());
            return 2;
        }
        if (img->cols != width || img->rows != height) {
            std::fprintf(stderr, "rig_frame_convert: %s is %dx%d, not %dx%d\n", paths[i].c_str(),
                         img->cols, img->rows, width, height);
            return 2;
        }
        const auto yuyv = toYuyv(*img);
        char name[32];
        std::snprintf(name, sizeof name, "frame-%04zu.yuyv", i);
        std::ofstream f(std::filesystem::path(out) / name, std::ios::binary);
        f.write(reinterpret_cast<const char*>(yuyv.data()),
                static_cast<std::streamsize>(yuyv.size()));
        if (!f) {
            std::fprintf(stderr, "rig_frame_convert: cannot write %s/%s\n", out.c_str(), name);
            return 1;
        }
    }
    std::printf("rig_frame_convert: %zu frame(s) of %dx%d in %s\n", paths.size(), width, height,
                out.c_str());
    return 0;
}
