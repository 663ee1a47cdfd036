// SPDX-License-Identifier: Apache-2.0
// The lower layer's source: its own header and SQLite, both allowed.
#include "low/low.h"

#include <sqlite3.h>
