// SPDX-License-Identifier: Apache-2.0
// The higher layer of the fixture: the lower layer is allowed, SQLite in a header is not.
#pragma once
#include <sqlite3.h>

#include "low/low.h"
