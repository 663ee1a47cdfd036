// SPDX-License-Identifier: Apache-2.0
// components.scad: simple models of the bought parts (Pi, LCD, cameras, bank, switch, vial) for the assembly pictures.
include <parameters.scad>
use <lib.scad>
use <grip.scad>

module pi_model() {
    color("ForestGreen") translate([pi_x1 - pi_board.y, pi_y0, pi_z0]) cube([pi_board.y, pi_board.x, pi_board.z]);
    // USB and Ethernet jacks at the front edge
    color("Silver") for (v = [[2, 15], [20, 35], [39, 54]])
        translate([pi_at(0, v[1]).x, pi_y0 + pi_board.x - 18 + pi_port_overhang, pi_pcb_top]) cube([v[1] - v[0], 18, pi_top_h - 0.5]);
    color("Silver") for (u = [11.2, 26, 39.5]) translate([pi_x1 - 7.5, pi_at(u, 0).y - 4, pi_pcb_top]) cube([8, 8, 3.2]);
    color("DarkSlateGray") translate([soc_xy.x - 7.5, soc_xy.y - 7.5, pi_pcb_top]) cube([15, 15, 2.4]);
    color("Black") translate([pi_x1 - pi_board.y + 1, pi_at(7.1, 0).y, pi_pcb_top]) cube([5, 51, 8.5]);
}

module lcd_model() {
    color("Black") translate([-lcd_frame.x / 2, lcd_y, lcd_zc - lcd_frame.y / 2]) cube([lcd_frame.x, lcd_frame.z, lcd_frame.y]);
    color("YellowGreen") translate([-lcd_view.x / 2, lcd_y - 0.01, lcd_zc - lcd_view.y / 2]) cube([lcd_view.x, 0.5, lcd_view.y]);
    color("DarkGreen") translate([-lcd_board.x / 2, lcd_y + lcd_frame.z, lcd_zc - lcd_board.y / 2]) cube([lcd_board.x, lcd_board.z, lcd_board.y]);
    color("RoyalBlue") translate([-21, lcd_y + lcd_frame.z + lcd_board.z, lcd_zc + lcd_board.y / 2 - 20]) cube([42, lcd_backpack_h, 19]);
}

module camera_model(i) {
    c = cam_centre(i);
    if (camera == "c270") {
        color("#202020") translate(c - cam_env_size / 2) rbox([[0, 0, 0], [cam_env_size.x, cam_env_size.y, cam_env_size.z]], 8);
        color("#4060a0") translate([c.x, c.y + cam_env_size.y / 2 + 0.01, c.z]) rotate([-90, 0, 0]) cylinder(d = 9, h = 0.5);
    } else {
        color("ForestGreen") translate([c.x - uvc32_board.x / 2, bar_front - uvc32_lens_h - uvc32_board.y, c.z - uvc32_board.z / 2])
            cube([uvc32_board.x, uvc32_board.y, uvc32_board.z]);
        color("#202020") translate([c.x, bar_front - uvc32_lens_h, c.z]) rotate([-90, 0, 0]) cylinder(d = uvc32_lens_d, h = uvc32_lens_h);
    }
}

module bank_model() {
    color("SteelBlue") grip_frame() translate([0, 0, -grip_bank_top - bank.z]) linear_extrude(bank.z) rrect([bank.y, bank.x], bank_r);
}

module switch_model() {
    if (trigger_switch == "tactile12") {
        color("#303030") translate([-tact.x / 2, tact_back + clr, trig_zc - tact.y / 2]) cube([tact.x, tact.z, tact.y]);
        color("#202020") translate([0, tact_front, trig_zc]) rotate([-90, 0, 0]) cylinder(d = tact_stem_d, h = tact_stem_h);
    } else {
        color("Silver") translate([0, trig_wall_in + 0.01, panel16_zc]) rotate([90, 0, 0]) cylinder(d = panel16_nut_d - 4, h = panel16_depth);
    }
}

module vial_model() {
    color("Gold", 0.7) translate([0, vial_y, vial_z]) rotate([0, 90, 0]) cylinder(d = vial.y, h = vial.x, center = true);
}
