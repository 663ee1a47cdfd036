// SPDX-License-Identifier: Apache-2.0
// body_bottom.scad: the lower body shell: floor, Pi standoffs, tripod nut, grip mount, cable channel; prints floor-down.
include <parameters.scad>
use <lib.scad>
use <shell.scad>

function body_bottom_print_size() = [2 * (ear_x + ear_d / 2), body_out[1].y - body_out[0].y, z_split + tongue_h + wall];
assert(fits_bed(body_bottom_print_size()), "body_bottom must fit the bed");
echo(str("PART|body_bottom|", body_bottom_print_size()));
body_bottom_print();

module body_bottom_print() translate([0, -(body_out[0].y + body_out[1].y) / 2, wall]) body_bottom();

module body_bottom() {
    difference() {
        union() {
            shell_walls(-wall, z_split);
            tongue();
            ears(-wall, z_split);
            bezel_rib_frame(0, z_split);
            for (p = pi_holes) translate(p) cylinder(d = pi_standoff_d, h = pi_standoff_h);
            translate([0, tripod_y, 0]) cylinder(d = tripod_boss_d, h = tripod_boss_h);
            cable_channel();
        }
        wall_openings();
        for (p = ear_pos) translate([p.x, p.y, -wall]) cs_hole(m3_clear_d, m3_cs_head_d, z_split + wall);
        for (p = pi_holes) translate([p.x, p.y, 0.6]) cylinder(d = m25_pilot_d, h = pi_standoff_h);
        // tripod: the nut sits on the floor, so a tripod screw pulls it against the floor
        translate([0, tripod_y, -wall - 1]) cylinder(d = tripod_hole_d, h = wall + 2);
        translate([0, tripod_y, 0]) hex_pocket(tripod_nut_af + 2 * clr, tripod_boss_h + 1);
        // grip: screws from inside into the grip's inserts, and the cable opening
        for (p = grip_inserts) translate([p.x, p.y, -wall - 1]) cylinder(d = m3_clear_d, h = wall + 2);
        translate([0, 0, -wall - 1]) linear_extrude(wall + 2) grip_opening_2d();
    }
}

// the lower shell's tongue: the inner part of the wall standing above the split plane
module tongue() {
    difference() {
        box([[cavity[0].x - tongue_t, cavity[0].y - tongue_t, z_split - 0.01],
             [cavity[1].x + tongue_t, cavity[1].y + tongue_t, z_split + tongue_h]]);
        box([[cavity[0].x, cavity[0].y, z_split - 1], [cavity[1].x, cavity[1].y, z_split + tongue_h + 1]]);
    }
}

// the opening over the grip: trigger wires and the power bank cable come up through it
module grip_opening_2d() {
    translate((grip_open[0] + grip_open[1]) / 2) rrect(grip_open[1] - grip_open[0], 2);
    if (trigger_switch == "tactile12")
        translate([-grip_leg_slot_w / 2, grip_open[1].y - 1]) square([grip_leg_slot_w, house_back_y + tact_leg_l - grip_open[1].y + 1]);
}

// floor ribs: a channel along the left wall from the LCD to the GPIO header, and one across
// from the grip opening to it (the LCD's I2C wires and the trigger's two wires)
module cable_channel() {
    gap = [chan_cross_y - chan_w / 2, chan_cross_y + chan_w / 2];
    for (ys = [[chan_y[0], gap[0]], [gap[1], chan_y[1]]])
        translate([chan_x - chan_rib.x / 2, ys[0], 0]) cube([chan_rib.x, ys[1] - ys[0], chan_rib.y]);
    for (y = [gap[0] - chan_rib.x, gap[1]])
        translate([chan_x, y, 0]) cube([grip_open[0].x - chan_x, chan_rib.x, chan_rib.y]);
}
