// SPDX-License-Identifier: Apache-2.0
// shell.scad: features both body shells share (the shell between two heights, bezel rib, wall openings).
include <parameters.scad>
use <lib.scad>

// the body's walls between heights z0 and z1 (the floor or roof is where z0 or z1 is outside the cavity)
module shell_walls(z0, z1) {
    difference() {
        rbox([[body_out[0].x, body_out[0].y, z0], [body_out[1].x, body_out[1].y, z1]], shell_r);
        box([[cavity[0].x, cavity[0].y, z0 < 0 ? 0 : z0 - 0.01], [cavity[1].x, cavity[1].y, z1 > cav_h ? cav_h : z1 + 0.01]]);
    }
}

// the rib behind the LCD bezel: with the back wall's lip it holds the bezel in a groove
module bezel_rib_frame(z0, z1) {
    intersection() {
        difference() {
            box([[cavity[0].x - 0.01, bezel_rib_y, -0.01], [cavity[1].x + 0.01, bezel_rib_y + bezel_rib_t, cav_h + 0.01]]);
            box([[cavity[0].x + bezel_rib, bezel_rib_y - 1, bezel_rib],
                 [cavity[1].x - bezel_rib, bezel_rib_y + bezel_rib_t + 1, cav_h - bezel_rib]]);
        }
        box([[-cav_w, -1, z0], [cav_w, bezel_rib_y + bezel_rib_t + 1, z1]]);
    }
}

// lugs at the four corners that carry the shell screws
module ears(z0, z1) {
    for (p = ear_pos) translate([p.x, p.y, z0]) cylinder(d = ear_d, h = z1 - z0);
}

// back (LCD), front (USB, Ethernet) and right (USB-C, micro-HDMI) openings
module wall_openings() {
    for (o = openings) box(o);
}
