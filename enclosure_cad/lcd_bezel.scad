// SPDX-License-Identifier: Apache-2.0
// lcd_bezel.scad: the back plate the 16x2 LCD is screwed to; the shells hold it in a groove; prints face-down.
include <parameters.scad>
use <lib.scad>

function lcd_bezel_print_size() = [cav_w - 2 * fit, cav_h - 2 * fit, bezel_t + lcd_frame.z];
assert(fits_bed(lcd_bezel_print_size()), "lcd_bezel must fit the bed");
echo(str("PART|lcd_bezel|", lcd_bezel_print_size()));
lcd_bezel_print();

module lcd_bezel_print() translate([0, cav_h / 2, -fit]) rotate([90, 0, 0]) lcd_bezel();

module lcd_bezel() {
    win = lcd_view + 2 * [bezel_window_margin, bezel_window_margin];
    chamfer = bezel_t - 1;
    wc = [lcd_view_offset.x, lcd_zc + lcd_view_offset.y]; // window centre (x, z)
    difference() {
        union() {
            box([[-cav_w / 2 + fit, fit, fit], [cav_w / 2 - fit, fit + bezel_t, cav_h - fit]]);
            for (h = lcd_holes) translate([h.x, fit + bezel_t - 0.01, h.y])
                    rotate([-90, 0, 0]) cylinder(d = lcd_standoff_d, h = lcd_frame.z + 0.01);
        }
        // window with a 45-degree bevel on the viewing side
        hull() {
            translate([wc.x, fit + 0.01, wc.y]) rotate([90, 0, 0]) linear_extrude(0.02)
                square(win + 2 * [chamfer, chamfer], center = true);
            translate([wc.x, fit + bezel_t + 1, wc.y]) rotate([90, 0, 0]) linear_extrude(2)
                square(win, center = true);
        }
        for (h = lcd_holes) translate([h.x, fit + 1, h.y])
                rotate([-90, 0, 0]) cylinder(d = m25_pilot_d, h = bezel_t + lcd_frame.z);
    }
}
