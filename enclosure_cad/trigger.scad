// SPDX-License-Identifier: Apache-2.0
// trigger.scad: the trigger that presses the switch in the grip (tactile: plunger and blade; panel: a cap); prints on its side.
include <parameters.scad>
use <lib.scad>

// the profile's extent in y (front to back) and z
trig_box_yz = trigger_switch == "tactile12"
    ? [[trig_wall_in - trig_flange[1], min(trig_top - trig_blade[1], trig_top - trig_ph - trig_flange[0])], [trig_front_y, trig_top]]
    : [[0, 0], [panel16_cap[1], panel16_cap[0]]];
function trigger_print_size() = trigger_switch == "tactile12"
    ? [trig_box_yz[1].y - trig_box_yz[0].y, trig_box_yz[1].x - trig_box_yz[0].x, trig_pw]
    : [panel16_cap[0], panel16_cap[0], panel16_cap[1]];
assert(fits_bed(trigger_print_size()), "trigger must fit the bed");
echo(str("PART|trigger|", trigger_print_size()));
trigger_print();

module trigger_print() {
    if (trigger_switch == "tactile12")
        translate([-(trig_box_yz[0].y + trig_box_yz[1].y) / 2, -(trig_box_yz[0].x + trig_box_yz[1].x) / 2, trig_pw / 2])
            rotate([0, 90, 0]) trigger();
    else
        trigger_cap();
}

// in the assembly frame, at rest
module trigger() {
    if (trigger_switch == "tactile12")
        rotate([90, 0, 90]) linear_extrude(trig_pw, center = true) trigger_profile();
    else
        translate([0, grip_ft + panel16_cap[1], panel16_zc]) rotate([90, 0, 0]) trigger_cap();
}

// (y, z) profile: flange inside the grip, plunger through the notch, curved finger blade outside
module trigger_profile() {
    c = trig_blade_c;
    r0 = trig_blade_r;
    r1 = trig_blade_r + trig_blade[0];
    back_at_top = c.x - sqrt(r1 * r1 - pow(trig_blade[1] / 2, 2));
    translate([trig_wall_in - trig_flange[1], trig_top - trig_ph - trig_flange[0]]) square([trig_flange[1] + 0.01, trig_ph + trig_flange[0]]);
    translate([trig_wall_in, trig_top - trig_ph]) square([back_at_top + 1 - trig_wall_in, trig_ph]);
    intersection() {
        translate(c) difference() { circle(r = r1, $fn = 96); circle(r = r0, $fn = 96); }
        translate([grip_ft, trig_top - trig_blade[1]]) square([c.x - grip_ft, trig_blade[1]]);
    }
}

// a cap for the panel button's actuator: top face on the bed
module trigger_cap() {
    difference() {
        cylinder(d = panel16_cap[0], h = panel16_cap[1]);
        translate([0, 0, 2]) cylinder(d = panel16_cap_d + 2 * fit, h = panel16_cap[1]);
    }
}
