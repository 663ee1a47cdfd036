// SPDX-License-Identifier: Apache-2.0
// camera_bar.scad: the bar holding both cameras parallel at the baseline, with the level-check vial slot; prints front-down.
include <parameters.scad>
use <lib.scad>

bar_bottom = roof_top;
bar_rear = y_front - bar_seat;
function camera_bar_print_size() = [bar_w, bar_top + vial_block.y - bar_bottom, bar_front - bar_rear];
assert(fits_bed(camera_bar_print_size()), "camera_bar must fit the bed");
echo(str("PART|camera_bar|", camera_bar_print_size()));
camera_bar_print();

// front face on the bed: flat and true, so both lenses look the same way
module camera_bar_print() translate([0, -(bar_bottom + bar_top + vial_block.y) / 2, bar_front]) rotate([-90, 0, 0]) camera_bar();

module camera_bar() {
    difference() {
        union() {
            // foot: a seat on the roof behind the clamp, a floor under the cameras and the clamp
            translate([-cav_w / 2, 0, 0]) rotate([90, 0, 90]) linear_extrude(cav_w)
                polygon([[bar_rear, bar_bottom], [bar_seat_front + 0.01, bar_bottom], [bar_seat_front + 0.01, bar_pocket_z],
                         [bar_seat_front - (bar_base_t - bar_floor_t), bar_bottom + bar_base_t], [bar_rear, bar_bottom + bar_base_t]]);
            box([[-bar_w / 2, bar_seat_front, bar_bottom], [bar_w / 2, bar_front, bar_pocket_z]]);
            box([[-bar_w / 2, bar_pb, bar_pocket_z - 0.01], [bar_w / 2, bar_front, bar_top]]);
            box([[-vial_block.x / 2, bar_pb, bar_top - 0.01], [vial_block.x / 2, bar_front, bar_top + vial_block.y]]);
            if (camera == "uvc32")
                for (i = [0, 1], h = uvc32_holes)
                    translate([cam_centre(i).x + h.x, bar_front - bar_front_t + 0.01, lens_z() + h.y])
                        rotate([90, 0, 0]) cylinder(d = 5, h = uvc32_lens_h - bar_front_t + 0.01);
        }
        // a wide rib between the pockets (bare boards) is hollowed, open at the back like the pockets
        if (bar_rib > 2 * wall + 10)
            box([[cam_pocket_box[0][1].x + wall, bar_pb - 1, bar_pocket_z], [cam_pocket_box[1][0].x - wall, bar_front - bar_front_t, bar_top - bar_top_t]]);
        for (i = [0, 1]) {
            c = cam_centre(i);
            box([cam_pocket_box[i][0] - [0, 1, 0], cam_pocket_box[i][1]]);
            translate([c.x, bar_front + 1, lens_z()]) rotate([90, 0, 0]) cylinder(d = cam_window_d, h = bar_front_t + 2);
            // the camera's cable turns down behind it and leaves through the foot, over the USB jacks
            translate([c.x, bar_pb + cam_cable_bay / 2, bar_bottom - 1])
                linear_extrude(bar_floor_t + 2) rotate(180) roofed_rect([cam_cable_w, cam_cable_bay]);
            if (camera == "uvc32")
                for (h = uvc32_holes)
                    translate([c.x + h.x, bar_front - bar_front_t - 1, lens_z() + h.y])
                        rotate([90, 0, 0]) cylinder(d = m2_pilot_d, h = uvc32_lens_h);
        }
        // inserts for the roof screws (from below) and the clamp screws (from behind)
        for (p = bar_screws) translate([p.x, p.y, bar_bottom - 0.01]) linear_extrude(insert_l + 1) teardrop(insert_d, -90);
        for (p = clamp_screws) translate([p.x, bar_pb - 0.01, p.y]) rotate([-90, 0, 0]) cylinder(d = insert_d, h = insert_l + 1);
        // bubble vial across the top, parallel to the baseline, with ticks at +-level_check_deg
        translate([0, vial_y, vial_z]) rotate([0, 90, 0])
            linear_extrude(vial.x + 2 * clr, center = true) teardrop(vial.y + 2 * clr, -90);
        for (sx = [-1, 1]) translate([sx * vial_tick, bar_pb - 1, bar_top + vial_block.y + 0.01]) rotate([-90, 0, 0])
            linear_extrude(bar_front - bar_pb + 2) polygon([[-0.8, 0], [0.8, 0], [0, 0.8]]);
    }
}

// height of the lens axes (the cameras' centres)
function lens_z() = cam_centre(0).z;
