// SPDX-License-Identifier: Apache-2.0
// assembly.scad: the whole handheld with its bought parts in place; explode > 0 pulls the parts apart.
include <parameters.scad>
use <body_bottom.scad>
use <body_top.scad>
use <camera_bar.scad>
use <camera_clamp.scad>
use <lcd_bezel.scad>
use <grip.scad>
use <grip_door.scad>
use <trigger.scad>
use <components.scad>

explode = 0;
assembly(explode);

module assembly(e = 0) {
    color("LightSlateGray") body_bottom();
    pi_model();
    translate([0, 0, 40 * e]) color("LightSteelBlue") body_top();
    translate([0, 30 * e, 75 * e]) {
        color("DimGray") camera_bar();
        for (i = [0, 1]) camera_model(i);
        vial_model();
        translate([0, -30 * e, 0]) color("Gray") camera_clamp();
    }
    translate([0, -45 * e, 0]) {
        color("#303030") lcd_bezel();
        translate([0, -5 * e, 0]) lcd_model();
    }
    translate([0, 0, -40 * e]) {
        color("#3c3c3c") grip();
        switch_model();
        translate([0, 30 * e, 0]) color("Crimson") trigger();
        // door and bank slide out along the grip's axis
        translate(-50 * e * [0, sin(grip_rake), cos(grip_rake)]) {
            color("#505050") grip_door();
            bank_model();
        }
    }
}
