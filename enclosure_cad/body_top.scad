// SPDX-License-Identifier: Apache-2.0
// body_top.scad: the upper body shell: roof, vents over the SoC, camera bar screws, shell screw inserts; prints roof-down.
include <parameters.scad>
use <lib.scad>
use <shell.scad>

function body_top_print_size() = [2 * (ear_x + ear_d / 2), body_out[1].y - body_out[0].y, roof_top - z_split];
assert(fits_bed(body_top_print_size()), "body_top must fit the bed");
echo(str("PART|body_top|", body_top_print_size()));
body_top_print();

module body_top_print() translate([0, (body_out[0].y + body_out[1].y) / 2, roof_top]) rotate([180, 0, 0]) body_top();

module body_top() {
    difference() {
        union() {
            shell_walls(z_split, roof_top);
            ears(z_split, roof_top);
            bezel_rib_frame(z_split, cav_h);
        }
        // rabbet for the lower shell's tongue
        box([[cavity[0].x - tongue_t - fit, cavity[0].y - tongue_t - fit, z_split - 1],
             [cavity[1].x + tongue_t + fit, cavity[1].y + tongue_t + fit, z_split + tongue_h + fit]]);
        wall_openings();
        for (p = ear_pos) translate([p.x, p.y, z_split - 0.01]) cylinder(d = insert_d, h = insert_l + 1);
        // vents over the SoC
        for (i = [0 : vent_count - 1])
            translate([soc_xy.x + (i - (vent_count - 1) / 2) * vent_pitch - vent_slot.x / 2, soc_xy.y - vent_slot.y / 2, cav_h - 1])
                cube([vent_slot.x, vent_slot.y, wall + 2]);
        // the camera bar's screws come up through the roof from inside
        for (p = bar_screws) translate([p.x, p.y, cav_h - 1]) cylinder(d = m3_clear_d, h = wall + 2);
    }
}
