// SPDX-License-Identifier: Apache-2.0
// The `rangefinder` program: hands argv and the standard streams to the command library.
#include <iostream>

#include "app/cli/cli.h"

int main(int argc, char** argv) {
    return rangefinder::cli::run(argc, argv, std::cout, std::cerr);
}
