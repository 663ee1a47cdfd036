// SPDX-License-Identifier: Apache-2.0
// exploded.scad: the assembly pulled apart along the directions it goes together.
include <parameters.scad>
use <assembly.scad>

assembly(1);
