// SPDX-License-Identifier: Apache-2.0
// camera_clamp.scad: the plate behind the camera bar that presses both cameras onto its front plate; prints flat.
include <parameters.scad>
use <lib.scad>

function camera_clamp_print_size() = [bar_w, bar_top - bar_pocket_z, clamp_t + (camera == "c270" ? cam_cable_bay - fit : 0)];
assert(fits_bed(camera_clamp_print_size()), "camera_clamp must fit the bed");
echo(str("PART|camera_clamp|", camera_clamp_print_size()));
camera_clamp_print();

module camera_clamp_print() translate([0, (bar_pocket_z + bar_top) / 2, -(bar_pb - clamp_t)]) rotate([90, 0, 0]) camera_clamp();

module camera_clamp() {
    difference() {
        union() {
            box([[-bar_w / 2, bar_pb - clamp_t, bar_pocket_z], [bar_w / 2, bar_pb, bar_top]]);
            // pads press a C270's back through foam; a bare board is screwed on instead
            if (camera == "c270")
                for (i = [0, 1], dx = [-1, 1])
                    translate([cam_centre(i).x + dx * clamp_pad_dx - clamp_pad_w / 2, bar_pb - 0.01, bar_pocket_z + clr + 4])
                        cube([clamp_pad_w, cam_cable_bay - fit + 0.01, cam_env_size.z - 8]);
        }
        for (p = clamp_screws) translate([p.x, bar_pb - clamp_t - 1, p.y]) rotate([-90, 0, 0]) cylinder(d = m3_clear_d, h = clamp_t + 2);
    }
}
