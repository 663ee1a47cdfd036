// SPDX-License-Identifier: Apache-2.0
// rig_frame_feeder: keeps writing YUYV frames (from rig_frame_convert) to a vivid output
// node, looping, so vivid's loopback shows them on the paired capture node as a camera would.
// It links no OpenCV on purpose: under emulation imgcodecs' ~140 libraries take 7-10 s to load.
#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <poll.h>

#include "tests/system/tools/v4l2_node.h"

namespace rangefinder::rig {

namespace {

std::atomic<bool> stopRequested{false};
void onSignal(int) {
    stopRequested = true;
}

struct Options {
    std::string device;
    std::vector<std::string> frames;
    std::uint32_t width = 640;
    std::uint32_t height = 480;
    int hold = 1;
    std::string readyFile;
};

// The frame files, in order: files as given, folders expanded to their *.yuyv sorted by name.
std::vector<std::filesystem::path> framePaths(const Options& opt) {
    std::vector<std::filesystem::path> paths;
    for (const std::filesystem::path p : opt.frames) {
        if (!std::filesystem::is_directory(p)) {
            paths.push_back(p);
            continue;
        }
        std::vector<std::filesystem::path> inDir;
        for (const auto& e : std::filesystem::directory_iterator(p))
            if (e.path().extension() == ".yuyv")
                inDir.push_back(e.path());
        std::sort(inDir.begin(), inDir.end());
        paths.insert(paths.end(), inDir.begin(), inDir.end());
    }
    return paths;
}

int feed(const Options& opt) {
    const auto paths = framePaths(opt);
    if (paths.empty()) {
        std::fprintf(stderr, "rig_frame_feeder: no .yuyv frames in the arguments\n");
        return 2;
    }
    const std::size_t frameSize = std::size_t{opt.width} * opt.height * 2;
    std::vector<std::vector<std::uint8_t>> frames;
    for (const auto& p : paths) {
        std::error_code ec;
        const auto size = std::filesystem::file_size(p, ec);
        std::vector<std::uint8_t> bytes(frameSize);
        std::ifstream f(p, std::ios::binary);
        if (ec || size != frameSize ||
            !f.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size))) {
            std::fprintf(stderr, "rig_frame_feeder: %s: not one %ux%u YUYV frame (%s)\n", p.c_str(),
                         opt.width, opt.height,
                         ec ? ec.message().c_str() : (std::to_string(size) + " bytes").c_str());
            return 2;
        }
        frames.push_back(std::move(bytes));
    }

    V4l2Node node(opt.device, true);
    if (auto opened = node.open(); !opened) {
        std::fprintf(stderr, "rig_frame_feeder: %s\n", opened.error().message.c_str());
        return 1;
    }
    auto fmt = node.setYuyv(opt.width, opt.height);
    if (!fmt) {
        std::fprintf(stderr, "rig_frame_feeder: %s\n", fmt.error().message.c_str());
        return 1;
    }
    if (fmt->width != opt.width || fmt->height != opt.height || fmt->sizeImage != frameSize) {
        std::fprintf(stderr, "rig_frame_feeder: %s takes %ux%u (%u bytes), not %ux%u\n",
                     opt.device.c_str(), fmt->width, fmt->height, fmt->sizeImage, opt.width,
                     opt.height);
        return 1;
    }

    // The loop: each frame `hold` times in a row.
    std::vector<std::size_t> sequence;
    for (std::size_t i = 0; i < frames.size(); ++i)
        sequence.insert(sequence.end(), static_cast<std::size_t>(opt.hold), i);

    // When the buffer count is a multiple of the loop's length, buffer b always holds frame
    // sequence[b % length] and is requeued untouched: no copy per frame under emulation.
    const std::size_t length = sequence.size();
    std::uint32_t wanted = 4;
    if (length <= 32)
        wanted = static_cast<std::uint32_t>(length * ((4 + length - 1) / length));
    auto count = node.mapBuffers(wanted);
    if (!count) {
        std::fprintf(stderr, "rig_frame_feeder: %s\n", count.error().message.c_str());
        return 1;
    }
    const bool fixed = *count % length == 0;
    std::size_t next = 0;
    auto fill = [&](std::uint32_t index) {
        const auto& f = frames[sequence[next++ % length]];
        std::copy(f.begin(), f.end(), node.buffer(index).begin());
    };
    for (std::uint32_t i = 0; i < *count; ++i) {
        fill(i);
        if (auto q = node.queue(i, fmt->sizeImage); !q) {
            std::fprintf(stderr, "rig_frame_feeder: %s\n", q.error().message.c_str());
            return 1;
        }
    }
    if (auto on = node.streamOn(); !on) {
        std::fprintf(stderr, "rig_frame_feeder: %s\n", on.error().message.c_str());
        return 1;
    }
    std::printf("rig_frame_feeder: %s streams %zu frame(s) x%d, %zu buffers%s\n",
                opt.device.c_str(), frames.size(), opt.hold, *count, fixed ? " (prefilled)" : "");
    std::fflush(stdout);
    if (!opt.readyFile.empty())
        std::ofstream(opt.readyFile) << "streaming\n";

    std::uint64_t shown = 0;
    while (!stopRequested) {
        pollfd p{node.fd(), POLLOUT, 0};
        const int n = poll(&p, 1, 2000);
        if (n < 0)
            continue; // EINTR: the signal flag decides
        if (p.revents & POLLERR) {
            // vivid reports a disconnect as POLLERR; DQBUF then says ENODEV.
            auto d = node.dequeue();
            std::fprintf(stderr, "rig_frame_feeder: %s lost (POLLERR%s%s)\n", opt.device.c_str(),
                         d ? "" : ", ", d ? "" : d.error().message.c_str());
            return 3;
        }
        if (n == 0)
            continue;
        auto d = node.dequeue();
        if (!d) {
            if (d.error().errnum == EAGAIN)
                continue;
            std::fprintf(stderr, "rig_frame_feeder: %s\n", d.error().message.c_str());
            return 3;
        }
        ++shown;
        if (!fixed)
            fill(d->index);
        if (auto q = node.queue(d->index, fmt->sizeImage); !q) {
            std::fprintf(stderr, "rig_frame_feeder: %s\n", q.error().message.c_str());
            return 3;
        }
    }
    (void)node.streamOff();
    std::printf("rig_frame_feeder: %s stopped after %llu frames\n", opt.device.c_str(),
                static_cast<unsigned long long>(shown));
    return 0;
}

} // namespace
} // namespace rangefinder::rig

int main(int argc, char** argv) {
    rangefinder::rig::Options opt;
    CLI::App app{"Writes YUYV frames to a V4L2 (vivid) output node in a loop until SIGTERM."};
    app.add_option("--device", opt.device, "video output node, e.g. /dev/video1")->required();
    app.add_option("--width", opt.width);
    app.add_option("--height", opt.height);
    app.add_option("--hold", opt.hold, "output frames each frame is shown for")
        ->check(CLI::Range(1, 1000));
    app.add_option("--ready-file", opt.readyFile, "created once streaming");
    app.add_option("frames", opt.frames, ".yuyv files or folders of them")->required();
    CLI11_PARSE(app, argc, argv);
    std::signal(SIGTERM, rangefinder::rig::onSignal);
    std::signal(SIGINT, rangefinder::rig::onSignal);
    return rangefinder::rig::feed(opt);
}
