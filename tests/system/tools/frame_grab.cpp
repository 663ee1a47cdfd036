// SPDX-License-Identifier: Apache-2.0
// rig_frame_grab: captures YUYV frames from a V4L2 capture node to files, or streams until
// the device is lost and reports how the loss looked (POLLERR, then ENODEV).
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <poll.h>

#include "tests/system/tools/v4l2_node.h"

namespace rangefinder::rig {

namespace {

struct Options {
    std::string device;
    std::uint32_t width = 640;
    std::uint32_t height = 480;
    int frames = 1;
    int skip = 0;
    std::string out = "frame";
    std::string match;
    std::size_t minDistinct = 1;
    bool untilLost = false;
    std::string readyFile;
    double timeoutS = 10;
};

struct Reference {
    std::string name;
    std::vector<char> bytes;
};

// The frames in `dir` (*.yuyv), to compare captured ones with.
std::vector<Reference> loadReferences(const std::string& dir) {
    std::vector<Reference> refs;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.path().extension() != ".yuyv")
            continue;
        std::ifstream f(e.path(), std::ios::binary);
        refs.push_back({e.path().filename().string(),
                        std::vector<char>((std::istreambuf_iterator<char>(f)), {})});
    }
    std::sort(refs.begin(), refs.end(), [](auto& a, auto& b) { return a.name < b.name; });
    return refs;
}

int fail(const NodeError& e) {
    std::fprintf(stderr, "rig_frame_grab: %s\n", e.message.c_str());
    return 1;
}

// Waits for the next frame until `deadline`; POLLERR is reported as an error with errnum 0.
tl::expected<Dequeued, NodeError> nextFrame(V4l2Node& node,
                                            std::chrono::steady_clock::time_point deadline) {
    while (std::chrono::steady_clock::now() < deadline) {
        pollfd p{node.fd(), POLLIN, 0};
        if (poll(&p, 1, 200) <= 0)
            continue;
        if (p.revents & POLLERR)
            return tl::unexpected(NodeError{0, node.path() + ": POLLERR"});
        auto d = node.dequeue();
        if (d || d.error().errnum != EAGAIN)
            return d;
    }
    return tl::unexpected(NodeError{ETIMEDOUT, node.path() + ": no frame in time"});
}

int grab(const Options& opt) {
    V4l2Node node(opt.device, false);
    if (auto o = node.open(); !o)
        return fail(o.error());
    auto fmt = node.setYuyv(opt.width, opt.height);
    if (!fmt)
        return fail(fmt.error());
    auto count = node.mapBuffers(4);
    if (!count)
        return fail(count.error());
    for (std::uint32_t i = 0; i < *count; ++i)
        if (auto q = node.queue(i, 0); !q)
            return fail(q.error());
    if (auto on = node.streamOn(); !on)
        return fail(on.error());
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(static_cast<int>(opt.timeoutS * 1000));

    if (opt.untilLost) {
        std::uint64_t frames = 0;
        for (;;) {
            auto d = nextFrame(node, deadline);
            if (!d) {
                if (d.error().errnum == ETIMEDOUT) {
                    std::printf("rig_frame_grab: %s not lost within %.0f s (%llu frames)\n",
                                opt.device.c_str(), opt.timeoutS,
                                static_cast<unsigned long long>(frames));
                    return 1;
                }
                // The loss: what poll said, then what the next ioctl says.
                const bool pollErr = d.error().errnum == 0;
                auto again = node.dequeue();
                const int e = again ? 0 : again.error().errnum;
                std::printf("rig_frame_grab: lost after %llu frames: %s; then %s\n",
                            static_cast<unsigned long long>(frames), d.error().message.c_str(),
                            again ? "VIDIOC_DQBUF succeeded" : again.error().message.c_str());
                return pollErr && e == ENODEV ? 0 : 1;
            }
            if (++frames == 1 && !opt.readyFile.empty())
                std::ofstream(opt.readyFile) << "streaming\n";
            if (auto q = node.queue(d->index, 0); !q)
                std::printf("rig_frame_grab: requeue: %s\n", q.error().message.c_str());
        }
    }

    const auto refs = opt.match.empty() ? std::vector<Reference>{} : loadReferences(opt.match);
    if (!opt.match.empty() && refs.empty()) {
        std::fprintf(stderr, "rig_frame_grab: no .yuyv frames in %s\n", opt.match.c_str());
        return 2;
    }
    int matched = 0;
    std::set<std::string> distinct;
    for (int n = 0; n < opt.skip + opt.frames; ++n) {
        auto d = nextFrame(node, deadline);
        if (!d)
            return fail(d.error());
        if (n >= opt.skip) {
            const auto buf = node.buffer(d->index);
            const std::span<const std::uint8_t> got(buf.data(), d->bytesUsed);
            std::string verdict;
            bool save = refs.empty();
            if (!refs.empty()) {
                auto same = std::find_if(refs.begin(), refs.end(), [&](const Reference& r) {
                    return r.bytes.size() == got.size() &&
                           std::equal(got.begin(), got.end(),
                                      reinterpret_cast<const std::uint8_t*>(r.bytes.data()));
                });
                save = same == refs.end();
                verdict =
                    save ? ", identical to none of " + opt.match : ", identical to " + same->name;
                if (!save) {
                    ++matched;
                    distinct.insert(same->name);
                }
            }
            const auto name = opt.out + "-" + std::to_string(n - opt.skip) + ".yuyv";
            if (save)
                std::ofstream(name, std::ios::binary)
                    .write(reinterpret_cast<const char*>(got.data()),
                           static_cast<std::streamsize>(got.size()));
            std::printf("rig_frame_grab: frame %d sequence %u, %u bytes%s%s\n", n - opt.skip,
                        d->sequence, d->bytesUsed, verdict.c_str(),
                        save ? (" (saved as " + name + ")").c_str() : "");
        }
        if (auto q = node.queue(d->index, 0); !q)
            return fail(q.error());
    }
    (void)node.streamOff();
    if (refs.empty())
        return 0;
    std::printf("rig_frame_grab: %d of %d frames identical to one written, %zu distinct\n", matched,
                opt.frames, distinct.size());
    return matched == opt.frames && distinct.size() >= opt.minDistinct ? 0 : 1;
}

} // namespace
} // namespace rangefinder::rig

int main(int argc, char** argv) {
    rangefinder::rig::Options opt;
    CLI::App app{"Captures YUYV frames from a V4L2 capture node, or waits for it to be lost."};
    app.add_option("--device", opt.device, "video capture node, e.g. /dev/video0")->required();
    app.add_option("--width", opt.width);
    app.add_option("--height", opt.height);
    app.add_option("--frames", opt.frames, "frames to capture (after --skip)");
    app.add_option("--skip", opt.skip, "frames to drop first");
    app.add_option("--out", opt.out, "file name prefix of saved frames");
    app.add_option("--match", opt.match,
                   "compare each frame with the .yuyv frames in this folder; saves only the "
                   "frames that match none; exit 1 unless all match");
    app.add_option("--min-distinct", opt.minDistinct,
                   "with --match: at least this many different frames must come");
    app.add_flag("--until-lost", opt.untilLost,
                 "stream until the device is lost; exit 0 if poll gave POLLERR and the next "
                 "VIDIOC_DQBUF ENODEV");
    app.add_option("--ready-file", opt.readyFile, "created at the first frame (--until-lost)");
    app.add_option("--timeout", opt.timeoutS, "seconds");
    CLI11_PARSE(app, argc, argv);
    return rangefinder::rig::grab(opt);
}
