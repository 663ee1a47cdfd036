// SPDX-License-Identifier: Apache-2.0
// rig_make_frames: writes a small dataset of seeded random-noise PNG pairs for the rig's
// loopback self-check (noise, so any byte the loopback changed shows in a comparison).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

int main(int argc, char** argv) {
    std::string out;
    int pairs = 2;
    int width = 640;
    int height = 480;
    std::uint64_t seed = 1;
    CLI::App app{"Writes DIR/manifest.csv and DIR/{left,right}-N.png of random noise."};
    app.add_option("--out", out, "dataset folder")->required();
    app.add_option("--pairs", pairs)->check(CLI::Range(1, 100));
    app.add_option("--width", width);
    app.add_option("--height", height);
    app.add_option("--seed", seed);
    CLI11_PARSE(app, argc, argv);

    std::filesystem::create_directories(out);
    std::ofstream manifest(std::filesystem::path(out) / "manifest.csv");
    manifest << "left,right\n";
    cv::RNG rng(seed);
    for (int i = 0; i < pairs; ++i) {
        for (const char* side : {"left", "right"}) {
            cv::Mat img(height, width, CV_8UC3);
            rng.fill(img, cv::RNG::UNIFORM, 0, 256);
            const std::string name = std::string(side) + "-" + std::to_string(i) + ".png";
            if (!cv::imwrite((std::filesystem::path(out) / name).string(), img)) {
                std::fprintf(stderr, "rig_make_frames: cannot write %s/%s\n", out.c_str(),
                             name.c_str());
                return 1;
            }
            manifest << name << (side[0] == 'l' ? "," : "\n");
        }
    }
    return manifest ? 0 : 1;
}
