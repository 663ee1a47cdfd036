// SPDX-License-Identifier: Apache-2.0
// grip.scad: the pistol grip: power bank pocket, trigger housing with the switch, inserts for body and door; prints top-down.
include <parameters.scad>
use <lib.scad>

// lowest and rearmost points are the corners of the flared door end
grip_end_front = grip_pt([0, grip_out.y / 2 + flare, -grip_len]);
grip_end_rear = grip_pt([0, -grip_out.y / 2 - flare, -grip_len]);
grip_box = [[-grip_out.x / 2 - flare, min(grip_rear_y, grip_end_rear.y), min(grip_end_front.z, grip_end_rear.z)],
            [grip_out.x / 2 + flare, max(grip_ft, grip_end_front.y), -wall]];
function grip_print_size() = grip_box[1] - grip_box[0];
assert(fits_bed(grip_print_size()), "grip must fit the bed");
echo(str("PART|grip|", grip_print_size()));
grip_print();

// the face that meets the body goes on the bed; the door end is open at the top
module grip_print() translate([0, (grip_box[0].y + grip_box[1].y) / 2, -wall]) rotate([180, 0, 0]) grip();

// the grip's own frame: axis along -z from where it meets the body (see grip_pt)
module grip_frame() translate([0, grip_yc, -wall]) rotate([-grip_rake, 0, 0]) children();

module grip_outer_2d(grow = 0) rrect(grip_out + 2 * [grow, grow], grip_r_out + grow);

module grip() {
    difference() {
        intersection() {
            union() {
                grip_frame() grip_tube();
                // solid top that holds the four inserts
                intersection() {
                    grip_frame() translate([0, 0, -grip_len]) linear_extrude(grip_len + grip_ext) grip_outer_2d();
                    box([[-grip_out.x, -50, -wall - grip_slab_h], [grip_out.x, 200, -wall]]);
                }
                trigger_housing();
            }
            box([[-grip_out.x, -100, -300], [grip_out.x, 300, -wall]]);
        }
        for (p = grip_inserts) translate([p.x, p.y, -wall - insert_l - 1]) cylinder(d = insert_d, h = insert_l + 1.01);
        translate([0, 0, -wall - grip_slab_h - 1]) linear_extrude(grip_slab_h + 2)
            translate((grip_open[0] + grip_open[1]) / 2) rrect(grip_open[1] - grip_open[0], 2);
        if (trigger_switch == "tactile12") tactile_cuts(); else panel16_cuts();
    }
}

// the tube: the bank pocket, open at both ends, flaring at the door end
module grip_tube() {
    difference() {
        union() {
            translate([0, 0, -grip_len]) linear_extrude(grip_len + grip_ext) grip_outer_2d();
            translate([0, 0, -grip_len]) linear_extrude(flare_h) grip_outer_2d(flare);
            hull() {
                translate([0, 0, -grip_len + flare_h - 0.01]) linear_extrude(0.01) grip_outer_2d(flare);
                translate([0, 0, -grip_len + flare_h + grip_flare_taper]) linear_extrude(0.01) grip_outer_2d();
            }
        }
        translate([0, 0, -grip_len - 1]) linear_extrude(grip_len + grip_ext + 2) rrect(grip_in, grip_r_in);
        for (p = door_inserts) translate([p.x, p.y, -grip_len - 0.01]) cylinder(d = insert_d, h = insert_l + 1);
    }
}

// a block with a vertical front face at the grip's top front: the trigger and its switch sit in it
module trigger_housing() {
    rbox([[-grip_out.x / 2, house_back_y - 1.2, house_bottom], [grip_out.x / 2, grip_ft, -wall]], grip_r_out);
}

module tactile_cuts() {
    sw = tact.x / 2 + clr;
    // notch for the plunger and room for its flange: open at the top, closed by the body's floor
    box([[-trig_pw / 2 - fit, trig_wall_in - 1, trig_top - trig_ph - fit], [trig_pw / 2 + fit, grip_ft + 1, 0]]);
    box([[-trig_pw / 2 - fit, tact_front + trig_lip_t, trig_top - trig_ph - trig_flange[0] - fit],
         [trig_pw / 2 + fit, trig_wall_in + 0.01, 0]]);
    // switch pocket, dropped in from above onto a 45-degree V floor
    translate([0, tact_back, 0]) rotate([-90, 0, 0]) linear_extrude(tact_front + trig_lip_t - tact_back)
        polygon([[-sw, 0], [sw, 0], [sw, -(trig_zc - tact.y / 2 - clr)], [0, -(trig_zc - tact.y / 2 - clr) + sw],
                 [-sw, -(trig_zc - tact.y / 2 - clr)]]);
    // the lip in front of the switch with a slot for the stem
    box([[-tact_stem_d / 2 - 0.5, tact_front - 0.01, trig_zc - tact_stem_d / 2 - 0.5], [tact_stem_d / 2 + 0.5, tact_front + trig_lip_t + 0.01, 0]]);
    // legs and wires beside the rib behind the switch, and up to the cable opening
    for (sx = [-1, 1]) translate([sx > 0 ? 4 : -sw, house_back_y, trig_zc - tact.y / 2 - clr])
        cube([sw - 4, tact_back - house_back_y + 0.01, -(trig_zc - tact.y / 2 - clr) + 1]);
    box([[-sw, house_back_y, -wall - grip_slab_h], [sw, tact_back - tact_rib + 0.01, 0]]);
    box([[-grip_leg_slot_w / 2, grip_open[1].y - 1, -wall - grip_slab_h - 1], [grip_leg_slot_w / 2, house_back_y + 0.01, 0]]);
}

module panel16_cuts() {
    // the button's bushing through the front wall, its body and nut behind it
    translate([0, grip_ft + 1, panel16_zc]) rotate([90, 0, 0]) linear_extrude(wall + 2) teardrop(panel16_hole_d, -90);
    translate([0, trig_wall_in + 0.01, panel16_zc]) rotate([90, 0, 0])
        linear_extrude(panel16_depth + 2) teardrop(panel16_nut_d + 2 * clr, -90);
}
