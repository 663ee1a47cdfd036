// SPDX-License-Identifier: Apache-2.0
// The lower layer of the fixture: including the higher one is the crossing to find.
#pragma once
#include "high/high.h"
