// SPDX-License-Identifier: Apache-2.0
// bom.scad: the bill of materials, echoed from the parameters; bom.sh turns the rows into the README's table.
include <parameters.scad>
use <body_bottom.scad>
use <body_top.scad>
use <camera_bar.scad>
use <camera_clamp.scad>
use <lcd_bezel.scad>
use <grip.scad>
use <grip_door.scad>
use <trigger.scad>

function n1(v) = round(v * 10) / 10;
function size(v) = str(n1(v.x), " x ", n1(v.y), " x ", n1(v.z), " mm");
// one row: group | quantity | item | what it is for
module row(group, qty, item, use) echo(str("BOM|", group, "|", qty, "|", item, "|", use));

for (w = wiring) echo(str("WIRE|", w[0], "|", w[1], "|", w[2]));

row("printed", 1, "body_bottom", str("lower shell; floor on the bed; ", size(body_bottom_print_size())));
row("printed", 1, "body_top", str("upper shell; roof on the bed; ", size(body_top_print_size())));
row("printed", 1, "camera_bar", str("camera bar; front face on the bed; ", size(camera_bar_print_size())));
row("printed", 1, "camera_clamp", str("clamp behind the cameras; back on the bed; ", size(camera_clamp_print_size())));
row("printed", 1, "lcd_bezel", str("LCD bezel; viewing face on the bed; ", size(lcd_bezel_print_size())));
row("printed", 1, "grip", str("grip; the face that meets the body on the bed; ", size(grip_print_size())));
row("printed", 1, "grip_door", str("power bank door; outside face on the bed; ", size(grip_door_print_size())));
row("printed", 1, "trigger", str(trigger_switch == "tactile12" ? "trigger; on its side; " : "trigger cap; top on the bed; ",
                                 size(trigger_print_size())));

row("electronics", 1, str("Raspberry Pi ", pi_model, " Model B"), str(pi_board.x, " x ", pi_board.y, " mm, M2.5 holes on ",
                                                                     pi_hole_pitch[0], " x ", pi_hole_pitch[1], " mm"));
row("electronics", 2, camera == "c270" ? "Logitech C270 webcam, clip removed" : "32 x 32 mm UVC camera board, M12 lens",
    str(size(cam_env_size), " envelope; lenses ", camera_baseline, " mm apart"));
row("electronics", 1, "16x2 character LCD, HD44780", str(lcd_board.x, " x ", lcd_board.y, " mm board, ", lcd_view.x, " x ",
                                                         lcd_view.y, " mm visible area"));
row("electronics", 1, "PCF8574 I2C backpack for the LCD", str("soldered behind the LCD, at most ", lcd_backpack_h, " mm deep"));
row("electronics", 1, trigger_switch == "tactile12" ? str("tactile switch ", tact.x, " x ", tact.y, " x ", tact.z + tact_stem_h, " mm")
                                                   : "16 mm panel push button, momentary, normally open",
    "the trigger; wired to the header as below");
row("electronics", 1, "power bank, USB-A output 5 V 3 A", str("at most ", bank.z, " x ", bank.x, " x ", bank.y, " mm (10 000 mAh class)"));
row("electronics", 1, "USB-A to USB-C cable, both plugs angled, 30 cm", "power bank to the Pi, inside the grip and body");
row("electronics", len(wiring), "female-female jumper wire, 15 cm", "LCD backpack and trigger to the Pi's header");
row("electronics", 1, str("bubble vial ", vial.y, " x ", vial.x, " mm, ", vial_mm_per_deg, " mm per degree"),
    str("level check: ticks at +-", level_check_deg, " degrees"));

row("fasteners", len(ear_pos) + len(grip_inserts) + len(door_inserts) + len(bar_screws) + len(clamp_screws),
    str("M3 heat-set insert, ", insert_od, " x ", insert_l, " mm"),
    str(len(ear_pos), " upper shell, ", len(grip_inserts), " grip top, ", len(door_inserts), " grip door, ",
        len(bar_screws), " camera bar seat, ", len(clamp_screws), " camera bar ends"));
row("fasteners", len(ear_pos), str("M3 x ", shell_screw, " countersunk, ISO 10642"), "shells: from below through the lower shell");
row("fasteners", len(door_inserts), str("M3 x ", door_screw, " countersunk, ISO 10642"), "power bank door");
row("fasteners", len(grip_inserts), str("M3 x ", grip_screw, " button head, ISO 7380"), "grip: from inside the body through its floor");
row("fasteners", len(bar_screws), str("M3 x ", bar_screw, " button head, ISO 7380"), "camera bar: from inside the body through the roof");
row("fasteners", len(clamp_screws), str("M3 x ", clamp_screw, " button head, ISO 7380"), "camera clamp");
row("fasteners", len(pi_holes), str("M2.5 x ", pi_screw, " pan head"), "Pi on its standoffs (cut their own thread)");
row("fasteners", len(lcd_holes), str("M2.5 x ", lcd_screw, " pan head"), "LCD on the bezel's standoffs");
if (camera == "uvc32") row("fasteners", 2 * len(uvc32_holes), "M2 x 5 pan head", "camera boards on the bar's standoffs");
row("fasteners", 1, "1/4\"-20 UNC hex nut", str(tripod_nut_af, " mm across flats: the tripod socket, pressed into the floor"));
if (camera == "c270") row("fasteners", 2, str("foam pad, ", cam_foam + 0.5, " mm thick, 20 x 20 mm"), "behind each camera, under the clamp");
