// SPDX-License-Identifier: Apache-2.0
// A source in a folder the table does not name.
#include <vector>
