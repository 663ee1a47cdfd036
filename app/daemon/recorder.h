// SPDX-License-Identifier: Apache-2.0
// Saves the frame pairs of a reading as a dataset (CONTRIBUTING.md) in the recordings folder,
// so real devices grow real test data.
#pragma once

#include <filesystem>

#include "app/appliance/ports.h"

namespace rangefinder::daemon {

class DatasetRecorder final : public appliance::Recorder {
public:
    explicit DatasetRecorder(std::filesystem::path dir) : dir_(std::move(dir)) {}

    // One folder per reading, named by its UTC time: left_/right_NNNNNN.png and a manifest
    // with the distance and status of each pair.
    tl::expected<std::string, std::string> record(const appliance::Completed& done) override;

private:
    std::filesystem::path dir_;
};

} // namespace rangefinder::daemon
