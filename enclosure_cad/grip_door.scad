// SPDX-License-Identifier: Apache-2.0
// grip_door.scad: the door at the end of the grip that closes the power bank pocket; prints outside face down.
include <parameters.scad>
use <lib.scad>
use <grip.scad>

function grip_door_print_size() = [grip_out.x + 2 * flare, grip_out.y + 2 * flare, door_t + door_lip];
assert(fits_bed(grip_door_print_size()), "grip_door must fit the bed");
echo(str("PART|grip_door|", grip_door_print_size()));
grip_door_print();

module grip_door_print() translate([0, 0, grip_len + door_t]) grip_door_local();

module grip_door() grip_frame() grip_door_local();

// in the grip's frame: the door's outside face at -grip_len - door_t
module grip_door_local() {
    difference() {
        union() {
            translate([0, 0, -grip_len - door_t]) linear_extrude(door_t) grip_outer_2d(flare);
            translate([0, 0, -grip_len - 0.01]) linear_extrude(door_lip + 0.01) rrect(grip_in - 2 * [fit, fit], grip_r_in - fit);
        }
        // hollow plug: a rim that locates the door and carries the bank
        translate([0, 0, -grip_len + 0.01 - 0.01]) linear_extrude(door_lip + 1)
            rrect(grip_in - 2 * [fit + 1.6, fit + 1.6], max(grip_r_in - fit - 1.6, 0.5));
        for (p = door_inserts) translate([p.x, p.y, -grip_len - door_t]) cs_hole(m3_clear_d, m3_cs_head_d, door_t);
    }
}
