// SPDX-License-Identifier: Apache-2.0
// A main for the harnesses outside the fuzz build: feeds each file of the given folders once.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

#include "tests/fuzz/fuzz_support.h"

namespace {

std::vector<std::filesystem::path> inputs(const std::filesystem::path& where) {
    std::vector<std::filesystem::path> files;
    if (std::filesystem::is_regular_file(where))
        files.push_back(where);
    else if (std::filesystem::is_directory(where))
        for (const auto& entry : std::filesystem::directory_iterator(where))
            if (entry.is_regular_file())
                files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

} // namespace

// Usage: fuzz_NAME FILE_OR_FOLDER...; exit 1 when there was nothing to replay.
int main(int argc, char** argv) {
    std::size_t replayed = 0;
    for (int i = 1; i < argc; ++i) {
        for (const auto& file : inputs(argv[i])) {
            std::ifstream in(file, std::ios::binary);
            const std::vector<char> data{std::istreambuf_iterator<char>(in), {}};
            std::cout << "replaying " << file.string() << " (" << data.size() << " bytes)\n";
            LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
            ++replayed;
        }
    }
    std::cout << replayed << " inputs replayed\n";
    return replayed > 0 ? 0 : 1;
}
