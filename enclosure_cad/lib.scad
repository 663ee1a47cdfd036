// SPDX-License-Identifier: Apache-2.0
// lib.scad: geometry helpers the parts share (boxes, rounded boxes, holes that print without supports).

// a box between two corners lo and hi
module box(b) translate(b[0]) cube(b[1] - b[0]);

// 2D rectangle of size s centred on the origin, corners rounded by r
module rrect(s, r) {
    r2 = min(r, s.x / 2 - 0.01, s.y / 2 - 0.01);
    if (r2 <= 0) square(s, center = true);
    else offset(r = r2) square([s.x - 2 * r2, s.y - 2 * r2], center = true);
}

// a box [lo, hi] with its vertical edges rounded by r
module rbox(b, r) {
    s = b[1] - b[0];
    translate([(b[0].x + b[1].x) / 2, (b[0].y + b[1].y) / 2, b[0].z]) linear_extrude(s.z) rrect([s.x, s.y], r);
}

// 2D circle with a 90-degree point towards `angle`: a hole whose top needs no support when the
// point faces up on the printer
module teardrop(d, angle = 90) {
    hull() {
        circle(d = d);
        rotate(angle - 45) square(d / 2);
    }
}

// 2D rectangle of size s centred on the origin with a 45-degree roof towards +y
module roofed_rect(s) {
    polygon([[-s.x / 2, -s.y / 2], [s.x / 2, -s.y / 2], [s.x / 2, s.y / 2], [0, s.y / 2 + s.x / 2],
             [-s.x / 2, s.y / 2]]);
}

// countersunk (90 degree) screw hole along +z from its head face at z = 0
module cs_hole(d, head_d, l) {
    translate([0, 0, -0.01]) cylinder(d = d, h = l + 0.02);
    translate([0, 0, -0.01]) cylinder(d1 = head_d + 0.02, d2 = 0, h = (head_d + 0.02) / 2);
}

// regular hexagon pocket across flats af, height h, from z = 0
module hex_pocket(af, h) cylinder(d = af / cos(30), h = h, $fn = 6);
