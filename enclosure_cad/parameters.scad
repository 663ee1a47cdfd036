// SPDX-License-Identifier: Apache-2.0
// parameters.scad: every dimension of the handheld body named once, the layout derived from them, and the design asserts.
//
// Units are mm and degrees. Assembly frame: X to the user's right (the user looks at the LCD
// on the back), Y forward (where the cameras look), Z up. Origin: the top of the body's floor,
// centred in X, at the inner face of the back wall. Parts are modelled in this frame; each part
// file turns its part into its print orientation (flat on the bed, z >= 0).

// ------------------------------------------------------------------------ printer and fits
bed = [220, 220, 250]; // build volume x, y, z
wall = 2.4;            // shell walls: six perimeters of a 0.4 mm nozzle
clr = 0.3;             // gap around a bought component, per side
fit = 0.2;             // gap between two printed parts that slide together, per side
$fa = 12;              // facet angle and size: coarse enough for fast CGAL renders
$fs = 0.8;

// ------------------------------------------------------------------------ fasteners
m3_clear_d = 3.4;   // M3 clearance hole
m3_head_d = 5.7;    // ISO 7380 button head (all non-countersunk M3 screws)
m3_head_h = 1.7;
m3_cs_head_d = 6.9; // ISO 10642 countersunk head, 90 degrees
insert_d = 4.0;     // hole for an M3 heat-set insert (M3 x 5.7 mm, 4.6 mm knurl)
insert_od = 4.6;
insert_l = 5.7;
insert_wall = 1.6;   // plastic left around an insert hole
m25_pilot_d = 2.2;   // M2.5 screw cut into a printed pilot hole (Pi, LCD)
m25_head_h = 2.0;
m2_pilot_d = 1.7;    // M2 screw into a pilot hole (bare camera board)
screw_lengths = [4, 5, 6, 8, 10, 12, 14, 16, 18, 20, 25, 30, 35, 40]; // what is sold

// ------------------------------------------------------------------------ Raspberry Pi 4 / 5
pi_model = 4;                  // 4 or 5: same board outline, holes and port edges
pi_board = [85, 56, 1.6];      // length (along the port-free short edge to the USB edge), width, thickness
pi_hole_inset = 3.5;           // first M2.5 hole from the port-free short edge and the power edge
pi_hole_pitch = [58, 49];      // M2.5 hole spacing along the length and the width
pi_hole_d = 2.7;
pi_top_h = 16;                 // tallest part above the board (the USB-A stack)
pi_under_h = 2;                // solder joints and the microSD card under the board
pi_port_overhang = 3;          // USB / Ethernet jacks beyond the board's short edge
pi_usb_span = [2, 54];         // USB / Ethernet jacks along the short edge, from the power edge
pi_power_span = [5, 46];       // USB-C (11.2) and both micro-HDMI (26, 39.5) along the long edge
pi_power_port_h = 8;           // plug overmould height over the power-edge ports
pi_soc = [26, 32];             // SoC centre from the port-free short edge and the power edge
pi_standoff_h = 9;             // board bottom above the floor: the grip screws and the tripod nut sit under it
pi_standoff_d = 6;
pi_power_gap = 10;             // power edge to the right wall: room for an angled USB-C plug inside
pi_lcd_gap = 2;                // least gap from the LCD backpack to the Pi's port-free edge

// ------------------------------------------------------------------------ 16x2 LCD, I2C backpack
lcd_board = [80, 36, 1.6];     // HD44780 1602 module board
lcd_hole_pitch = [75, 31];     // its four M2.5/M3 holes
lcd_frame = [71.2, 24.2, 8];   // black frame around the glass, in front of the board (w, h, thickness)
lcd_view = [64.5, 16];         // visible area
lcd_view_offset = [0, 0];      // visible area centre from the board centre (x, z)
lcd_backpack_h = 12;           // PCF8574 backpack behind the board (header, board, parts)
lcd_margin = 3;                // board edge to the cavity wall
lcd_standoff_d = 5;
bezel_t = 3;                   // LCD bezel plate
bezel_window_margin = 0.5;     // window beyond the visible area, per side
bezel_rib = 1.6;               // retaining rib behind the bezel: how far it stands off the wall
bezel_rib_t = 2;
back_lip = 3;                  // frame of the back wall that holds the bezel from behind

// ------------------------------------------------------------------------ cameras
camera = "c270";               // "c270": Logitech C270, clip removed; "uvc32": bare 32x32 mm UVC board
camera_baseline = 80;          // lens centre to lens centre; app/ranging/rig.h must agree (tested)
c270_body = [73, 23, 32];      // C270 shell without its clip: width, depth, height
c270_window_d = 14;            // front window around the lens
uvc32_board = [32, 1.6, 32];   // bare UVC board: width, thickness, height
uvc32_hole_pitch = 28;         // its M2 holes, square pattern
uvc32_lens_d = 14;             // M12 lens holder barrel
uvc32_lens_h = 20;             // board front to the barrel tip
uvc32_back_h = 6;              // parts and connector behind the board
cam_foam = 1.5;                // foam pad between camera back and clamp
cam_cable_bay = 8;             // room behind the camera where its cable turns down
cam_cable_w = 10;              // cable channel through the bar's foot
usb_plug_len = 30;             // USB-A plug and its bend beyond the Pi's jacks, under the bar
bar_front_t = 2.4;
bar_base_t = 8;                // seat of the bar on the roof: holds the inserts for the roof screws
bar_floor_t = 3;               // floor under the cameras, over the USB plugs
bar_top_t = 2.4;
bar_end_w = 9;                 // end walls: hold the clamp inserts
bar_seat = 20;                 // how far the foot reaches back over the roof
bar_screw_dx = 31;             // roof screws either side of the centre line
clamp_t = 3;
clamp_pad_w = 4;
clamp_pad_dx = 14;             // pads either side of each camera centre (C270 only)

// level check: a bubble vial in a slot on top of the bar with ticks at +-level_check_deg of roll
vial = [40, 10];               // tube vial length, diameter
vial_mm_per_deg = 4;           // bubble travel per degree of tilt (a 30'/2 mm vial)
level_check_deg = 4;           // ticks: the rig is level within this many degrees

// ------------------------------------------------------------------------ trigger
trigger_switch = "tactile12";  // "tactile12": 12x12 mm tactile switch; "panel16": 16 mm panel push button
tact = [12, 12, 4.3];          // tactile switch body: width, height, depth (along the stem)
tact_stem_h = 3;               // stem beyond the body (12x12x7.3 switch)
tact_stem_d = 4;
tact_travel = 0.3;
tact_leg_l = 4;                // legs and solder joints behind the body
panel16_hole_d = 16.2;
panel16_nut_d = 22;            // nut across corners behind the wall
panel16_depth = 25;            // body behind the wall
panel16_cap_d = 12.5;          // actuator the trigger cap fits on
trig_pw = 10;                  // trigger width (plunger and blade: one profile, prints on its side)
trig_flange = [3, 2];          // retaining flange inside the grip: reach below the notch, thickness
trig_blade = [5, 24];          // finger blade: thickness, length
trig_blade_r = 30;             // radius of its concave finger face
trig_gap = 1.5;                // blade to grip at rest
trig_lip_t = 1.2;              // lip in front of the switch
panel16_cap = [18, 8];         // trigger cap on a panel button: diameter, height

// ------------------------------------------------------------------------ wiring to the Pi's 40-pin header
wiring = [["LCD backpack GND", 6, "GND"], ["LCD backpack VCC", 2, "5V"], ["LCD backpack SDA", 3, "GPIO2 (I2C1 SDA)"],
          ["LCD backpack SCL", 5, "GPIO3 (I2C1 SCL)"], ["trigger switch", 11, "GPIO17"], ["trigger switch", 9, "GND"]];

// ------------------------------------------------------------------------ grip and power bank
bank = [68, 22, 100];          // 10 000 mAh power bank: width (front to back in the grip), thickness, length
bank_r = 3;                    // its corner radius
grip_rake = 15;                // grip leans back by this much
grip_rear_y = 6;               // grip's rear face under the body
grip_slab_h = 8;               // solid top of the grip holding the four inserts
door_t = 3;
door_lip = 3;                  // door plug into the grip
flare = 6;                     // grip flares out at the door to hold its inserts
flare_h = 10;

// ------------------------------------------------------------------------ body shells
shell_r = 3;                   // vertical edge rounding of the body
ear_d = 9;                     // corner lugs that carry the shell screws
ear_inset = 8;                 // lugs from the back and front walls
split_above_pcb = 4;           // shells split this far above the Pi's board
tongue_t = 1.0;                // tongue of the lower shell into the upper one
tongue_h = 3;
vent_slot = [2.4, 30];         // roof vents over the SoC
vent_count = 6;
vent_pitch = 5;
tripod_nut_af = 11.11;         // 1/4"-20 UNC hex nut, 7/16" across flats
tripod_nut_h = 5.56;
tripod_hole_d = 6.8;
tripod_plate = 44;             // quick-release plate length that must clear the trigger
chan_rib = [1.6, 4];           // cable channel ribs on the floor: thickness, height
chan_w = 8;

// ======================================================================== derived layout
// (OpenSCAD evaluates these in order: each uses only what is above it)
function vmin(a, b) = [for (i = [0 : len(a) - 1]) min(a[i], b[i])];
function vmax(a, b) = [for (i = [0 : len(a) - 1]) max(a[i], b[i])];
// a box is [lo, hi]; gap is a number or a per-axis vector
function inside(inner, outer, gap = 0) = let(g = is_list(gap) ? gap : [gap, gap, gap])
    inner[0].x >= outer[0].x + g.x && inner[0].y >= outer[0].y + g.y && inner[0].z >= outer[0].z + g.z
    && inner[1].x <= outer[1].x - g.x && inner[1].y <= outer[1].y - g.y && inner[1].z <= outer[1].z - g.z;
function apart(a, b, gap = 0) =
    a[1].x + gap <= b[0].x || b[1].x + gap <= a[0].x || a[1].y + gap <= b[0].y || b[1].y + gap <= a[0].y
    || a[1].z + gap <= b[0].z || b[1].z + gap <= a[0].z;
function fits_bed(size) = size.x <= bed.x && size.y <= bed.y && size.z <= bed.z;
// the longest sold screw length in [lo, hi] (undef if none)
function screw_len(lo, hi) = let(c = [for (l = screw_lengths) if (l >= lo && l <= hi) l]) len(c) ? c[len(c) - 1] : undef;

// ---- cavity width and height, and the LCD behind the bezel
cav_w = lcd_board.x + 2 * lcd_margin;
lcd_y = fit + bezel_t;                      // front of the LCD frame, against the bezel
lcd_env = [[-lcd_board.x / 2, lcd_y, lcd_margin],
           [lcd_board.x / 2, lcd_y + lcd_frame.z + lcd_board.z + lcd_backpack_h, lcd_margin + lcd_board.y]];
lcd_zc = lcd_margin + lcd_board.y / 2;
lcd_holes = [for (dx = [-1, 1], dz = [-1, 1]) [dx * lcd_hole_pitch.x / 2, lcd_zc + dz * lcd_hole_pitch.y / 2]]; // (x, z)
bezel_rib_y = bezel_t + 2 * fit;
pi_z0 = pi_standoff_h;                      // Pi board bottom
pi_pcb_top = pi_z0 + pi_board.z;
cav_h = max(lcd_board.y + 2 * lcd_margin, pi_pcb_top + pi_top_h + clr);

// ---- grip: a tube leaning back by grip_rake, built in its own frame (axis -z, top at 0)
grip_in = [bank.y + 2 * clr, bank.x + 2 * clr];   // inner section: x (thickness), y (front to back)
grip_out = grip_in + [2 * wall, 2 * wall];
grip_r_in = bank_r + clr;
grip_r_out = grip_r_in + wall;
grip_half_d = grip_out.y / 2 / cos(grip_rake);   // half depth of the tube where it meets the body
grip_yc = grip_rear_y + grip_half_d;             // the grip axis meets the body's underside here
grip_ft = grip_yc + grip_half_d;                 // front of the grip's top
// grip frame -> assembly frame (the grip parts use the same transform)
function grip_pt(p) = [p.x, grip_yc + p.y * cos(grip_rake) + p.z * sin(grip_rake),
                       -wall - p.y * sin(grip_rake) + p.z * cos(grip_rake)];
grip_ext = grip_out.y / 2 * tan(grip_rake) + 1;  // tube above its frame's top, cut off by the body
grip_flare_taper = flare * tan(60);
door_inserts = [for (sy = [-1, 1]) [0, sy * (grip_in.y / 2 + (wall + flare) / 2)]]; // grip frame (x, y)
grip_ins_x = grip_out.x / 2 - insert_wall - insert_d / 2;
grip_ins_rear_y = grip_rear_y + insert_wall + insert_d / 2 + 0.5;

// ---- trigger housing at the grip's top front (assembly frame, vertical front face at grip_ft)
trig_ph = tact.y;                                 // plunger height: fills the notch under the floor
trig_zc = -wall - fit - trig_ph / 2;              // plunger and switch centre height
trig_top = trig_zc + trig_ph / 2;
trig_wall_in = grip_ft - wall;                    // inner face of the front wall
tact_front = trig_wall_in - trig_flange[1] - tact_stem_h;   // switch body front (stem tip at the flange at rest)
tact_back = tact_front - tact.z - clr;
tact_rib = 2;                                     // rib behind the switch body
house_bottom = trigger_switch == "tactile12"
    ? trig_zc - tact.y / 2 - clr - (tact.x / 2 + clr) - 1.2   // V floor under the switch
    : -wall - grip_slab_h - panel16_nut_d - 2;
panel16_zc = -wall - grip_slab_h - panel16_nut_d / 2 - 1;
house_back_y = trigger_switch == "tactile12" ? tact_back - tact_rib - tact_leg_l : trig_wall_in - panel16_depth;
// the bank's top (in the grip frame, at -grip_bank_top) stops clr under the slab at its rear edge
// and clr under the trigger housing's bottom at the housing's back
grip_bank_top = max((grip_slab_h + clr + grip_in.y / 2 * sin(grip_rake)) / cos(grip_rake),
                    cos(grip_rake) * (-wall - tan(grip_rake) * (house_back_y - grip_yc) - house_bottom + clr + 0.01));
grip_len = grip_bank_top + bank.z + clr + door_lip;
grip_ins_front_y = house_back_y - 1.2 - insert_wall - insert_d / 2;
grip_inserts = [for (sx = [-1, 1], y = [grip_ins_rear_y, grip_ins_front_y]) [sx * grip_ins_x, y]];
grip_open = [[-grip_in.x / 2 + 1, grip_ins_rear_y + insert_d / 2 + 1.5],
             [grip_in.x / 2 - 1, grip_ins_front_y - insert_d / 2 - 1.5]];  // cable opening (x, y)
grip_leg_slot_w = 10;                             // from the opening forward to the switch legs
tact_env = [[-tact.x / 2, tact_back + clr, trig_zc - tact.y / 2], [tact.x / 2, tact_front, trig_zc + tact.y / 2]];
// the trigger's finger blade: a ring sector, concave face forward
trig_blade_c = [grip_ft + trig_gap + trig_blade_r + trig_blade[0], trig_top - trig_blade[1] / 2];
trig_front_y = trigger_switch == "tactile12"
    ? trig_blade_c.x - sqrt(pow(trig_blade_r, 2) - pow(trig_blade[1] / 2, 2))
    : grip_ft + panel16_cap[1];

// ---- tripod nut: far enough ahead of the trigger for a quick-release plate
tripod_y = trig_front_y + 2 + tripod_plate / 2;
tripod_boss_d = tripod_nut_af / cos(30) + 2 * wall;
tripod_boss_h = tripod_nut_h + 0.4;

// ---- cavity length, the Pi: port-free edge towards the LCD, USB jacks at the front wall,
// power edge on the right
cav_d = max(lcd_env[1].y + pi_lcd_gap + pi_board.x + pi_port_overhang + clr, tripod_y + tripod_boss_d / 2);
pi_y0 = cav_d - clr - pi_port_overhang - pi_board.x;
pi_x1 = cav_w / 2 - pi_power_gap;           // power edge
// board coordinates: u along the length from the port-free edge, v across from the power edge
function pi_at(u, v) = [pi_x1 - v, pi_y0 + u];
pi_holes = [for (i = [0, 1], j = [0, 1]) pi_at(pi_hole_inset + i * pi_hole_pitch[0], pi_hole_inset + j * pi_hole_pitch[1])];
pi_env = [[pi_x1 - pi_board.y, pi_y0, pi_z0 - pi_under_h],
          [pi_x1, pi_y0 + pi_board.x + pi_port_overhang, pi_pcb_top + pi_top_h]];
cavity = [[-cav_w / 2, 0, 0], [cav_w / 2, cav_d, cav_h]];
body_out = [[-cav_w / 2 - wall, -wall, -wall], [cav_w / 2 + wall, cav_d + wall, cav_h + wall]];
roof_top = body_out[1].z;
y_front = body_out[1].y;
z_split = pi_pcb_top + split_above_pcb;
ear_x = cav_w / 2 + tongue_t + fit + 0.8 + insert_d / 2;   // insert hole outside the tongue
ear_pos = [for (sx = [-1, 1], y = [ear_inset, cav_d - ear_inset]) [sx * ear_x, y]];
soc_xy = pi_at(pi_soc[0], pi_soc[1]);

// ---- wall openings: [lo, hi] boxes; each crosses the split plane, so neither shell needs a bridge
back_opening = [[-cav_w / 2 + back_lip, -wall - 1, back_lip], [cav_w / 2 - back_lip, 0.01, cav_h - back_lip]];
usb_opening = [[pi_at(0, pi_usb_span[1]).x, cav_d - 1, pi_pcb_top - 1],
               [pi_at(0, pi_usb_span[0]).x, y_front + 1, pi_pcb_top + pi_top_h + 1]];
power_opening = [[cav_w / 2 - 1, pi_at(pi_power_span[0], 0).y, pi_pcb_top - pi_power_port_h / 2 + 1.5],
                 [cav_w / 2 + wall + 1, pi_at(pi_power_span[1], 0).y, pi_pcb_top + pi_power_port_h / 2 + 1.5]];
openings = [back_opening, usb_opening, power_opening];

// ---- cable channel on the floor: along the left wall from the LCD to the GPIO header, and
// across from the grip's cable opening
chan_x = -cav_w / 2 + chan_w + chan_rib.x / 2;     // rib along the left wall
chan_y = [lcd_env[1].y + 1, pi_y0 + 60];
chan_cross_y = grip_open[1].y - chan_w / 2 - chan_rib.x - 1;

// ---- cameras and their bar (in front of the body, over the Pi's USB jacks and the plugs)
cam_env_size = camera == "c270" ? c270_body
             : [uvc32_board.x, uvc32_lens_h - bar_front_t + uvc32_board.y + uvc32_back_h, uvc32_board.z];
cam_window_d = camera == "c270" ? c270_window_d : uvc32_lens_d + 2 * clr;
cam_pocket = [cam_env_size.x + 2 * clr, cam_env_size.y + cam_foam + cam_cable_bay, cam_env_size.z + 2 * clr];
bar_overhang = max(usb_plug_len, bar_front_t + cam_pocket.y + clr);
bar_front = y_front + bar_overhang;
bar_pb = bar_front - bar_front_t - cam_pocket.y; // back of the camera pockets
bar_w = camera_baseline + cam_pocket.x + 2 * bar_end_w;
bar_pocket_z = roof_top + bar_floor_t;
bar_top = bar_pocket_z + cam_pocket.z + bar_top_t;
bar_rib = camera_baseline - cam_pocket.x;         // between the two pockets
function cam_centre(i) = [(2 * i - 1) * camera_baseline / 2, bar_front - bar_front_t - cam_env_size.y / 2,
                          bar_pocket_z + clr + cam_env_size.z / 2];
cam_env = [for (i = [0, 1]) [cam_centre(i) - cam_env_size / 2, cam_centre(i) + cam_env_size / 2]];
cam_pocket_box = [for (i = [0, 1]) [[cam_centre(i).x - cam_pocket.x / 2, bar_pb, bar_pocket_z],
                                    [cam_centre(i).x + cam_pocket.x / 2, bar_front - bar_front_t, bar_pocket_z + cam_pocket.z]]];
bar_screw_y = y_front - bar_seat / 2;
bar_screws = [for (sx = [-1, 1]) [sx * bar_screw_dx, bar_screw_y]];
bar_seat_front = bar_pb - clamp_t - fit;          // the seat ends behind the clamp, rising at 45 degrees
bar_clamp_x = bar_w / 2 - bar_end_w / 2;
bar_clamp_z = (bar_pocket_z + bar_top - bar_top_t) / 2;
clamp_screws = [for (sx = [-1, 1]) [sx * bar_clamp_x, bar_clamp_z]]; // (x, z)
uvc32_holes = [for (dx = [-1, 1], dz = [-1, 1]) uvc32_hole_pitch / 2 * [dx, dz]]; // around each lens (x, z)
vial_block = [vial.x + 2 * clr + 2 * 3, vial.y * 0.75 + 1.2];
vial_y = (bar_pb + bar_front) / 2;
vial_z = bar_top + 1.2 + vial.y / 2 + clr;        // vial axis
vial_tick = level_check_deg * vial_mm_per_deg;    // tick offset from the vial centre

// ---- screws, from what they clamp: at least 3 mm into an insert, 3-5 mm into a pilot hole (BOM, asserts)
shell_screw = screw_len(z_split + wall + 3, z_split + wall + insert_l + 0.5);
grip_screw = screw_len(wall + 3, wall + insert_l + 0.5);
door_screw = screw_len(door_t + 3, door_t + insert_l + 0.5);
bar_screw = screw_len(wall + 3, wall + insert_l + 0.5);
clamp_screw = screw_len(clamp_t + 3, clamp_t + insert_l + 0.5);
pi_screw = screw_len(pi_board.z + 3, pi_board.z + 5);
lcd_screw = screw_len(lcd_board.z + 3, lcd_board.z + 5);

// ======================================================================== design asserts
assert(wall >= 2, "walls must be at least 2 mm");
assert(clr > 0 && fit > 0, "print clearances must be positive");
// the baseline: the bar holds the two cameras parallel (same y, z; no toe-in) at the baseline
assert(norm(cam_centre(1) - cam_centre(0)) == camera_baseline, "camera centres must be one baseline apart");
assert(cam_centre(0).y == cam_centre(1).y && cam_centre(0).z == cam_centre(1).z, "cameras must be level and side by side");
assert(bar_rib >= wall, str("baseline ", camera_baseline, " mm is too short for two ", camera, " pockets"));
assert(camera == "c270" || camera == "uvc32", "camera must be c270 or uvc32");
assert(trigger_switch == "tactile12" || trigger_switch == "panel16", "trigger_switch must be tactile12 or panel16");
assert(level_check_deg >= 3 && level_check_deg <= 5, "level check ticks are for 3 to 5 degrees");
assert(vial_tick + 2 < vial.x / 2, "level ticks must lie on the vial");
// every component envelope inside its cavity with the print clearance, and apart from the others
assert(inside(pi_env, cavity, clr - 0.001), "Pi must fit the cavity");
assert(pi_y0 >= lcd_env[1].y + pi_lcd_gap, "Pi must sit behind the LCD");
assert(inside(lcd_env, cavity, clr), "LCD must fit the cavity");
assert(apart(pi_env, lcd_env, clr), "Pi and LCD must not touch");
assert(lcd_board.x / 2 + clr <= cav_w / 2 - bezel_rib && lcd_board.y / 2 + clr <= cav_h / 2 - bezel_rib,
       "the bezel rib must clear the LCD board");
assert(lcd_frame.x <= cav_w - 2 * back_lip, "the LCD frame must show through the back opening");
assert(lcd_view.x + 2 * bezel_window_margin < lcd_frame.x && lcd_view.y + 2 * bezel_window_margin < lcd_frame.y,
       "the bezel window must stay on the LCD frame");
// (the camera's front face rests on the front plate: no gap along y)
for (i = [0, 1]) assert(inside(cam_env[i], cam_pocket_box[i], [clr - 0.001, 0, clr - 0.001]), "camera must fit its pocket");
assert(bar_pb >= y_front + clr - 0.001, "camera cable channels must open in front of the body");
assert(bar_overhang >= usb_plug_len, "the bar must cover the USB plugs");
assert(bar_screw_dx + insert_d / 2 + insert_wall <= cav_w / 2 - tongue_t - fit, "bar screws must go through the roof");
assert(bar_base_t >= insert_l + 2, "the bar's seat must be deeper than its inserts");
assert(bar_floor_t + (bar_seat_front - bar_screw_y - insert_d / 2) >= insert_l + 1.5, "the bar's inserts must stay clear of its 45-degree seat");
assert(abs(soc_xy.y - y_front) > vent_slot.y / 2 + bar_seat, "vents must not be under the bar");
for (o = openings) assert(o[0].z < z_split && o[1].z > z_split, "every wall opening must cross the split plane");
assert(z_split > pi_pcb_top && z_split < cav_h, "the split plane must lie inside the body");
assert(inside([[-bank.y / 2, -bank.x / 2, -grip_len + door_lip], [bank.y / 2, bank.x / 2, -grip_bank_top]],
              [[-grip_in.x / 2, -grip_in.y / 2, -grip_len + door_lip - clr], [grip_in.x / 2, grip_in.y / 2, 0]], clr - 0.001),
       "the power bank must fit the grip");
// the bank's top, where the trigger housing sits above it, stays below the housing
let (yl = (house_back_y - grip_yc + grip_bank_top * sin(grip_rake)) / cos(grip_rake))
    assert(grip_pt([0, min(yl, grip_in.y / 2), -grip_bank_top]).z < house_bottom - clr, "the bank must clear the trigger housing");
for (p = door_inserts) assert(abs(p.y) - insert_od / 2 >= grip_in.y / 2 + 1 && abs(p.y) + m3_cs_head_d / 2 <= grip_out.y / 2 + flare - 0.5,
                             "the door's inserts and countersinks must sit in the grip's flare");
assert(grip_ins_front_y - insert_d / 2 - grip_ins_rear_y - insert_d / 2 > 10, "grip too short for its cable opening");
assert(trigger_switch != "tactile12" || tact_stem_h - trig_lip_t > tact_travel + fit, "the switch stem must reach the trigger");
assert(trigger_switch != "tactile12" || inside(tact_env, [[-grip_in.x / 2, house_back_y, house_bottom], [grip_in.x / 2, trig_wall_in, -wall]], [clr, 0, fit - 0.001]),
       "the switch must fit the trigger housing");
// parts under the Pi: grip screw heads and the tripod nut
for (p = grip_inserts) assert(m3_head_h + clr <= pi_env[0].z && m3_head_h + clr <= lcd_env[0].z, "grip screw heads must clear the Pi and LCD");
for (p = grip_inserts) assert(p.y - m3_head_d / 2 > bezel_rib_y + bezel_rib_t, "grip screw heads must clear the bezel rib");
assert(tripod_boss_h + clr <= pi_env[0].z, "the tripod nut must sit under the Pi");
assert(tripod_y + tripod_boss_d / 2 <= cav_d, "the tripod nut must sit under the body");
for (p = ear_pos) assert(apart([[p.x - ear_d / 2, p.y - ear_d / 2, 0], [p.x + ear_d / 2, p.y + ear_d / 2, cav_h]], pi_env, clr)
                         && apart([[p.x - ear_d / 2, p.y - ear_d / 2, 0], [p.x + ear_d / 2, p.y + ear_d / 2, cav_h]], lcd_env, clr),
                         "shell lugs must clear the Pi and the LCD");
for (p = pi_holes) assert(norm(p - [0, tripod_y]) > (tripod_boss_d + pi_standoff_d) / 2, "tripod boss must clear the Pi standoffs");
// fasteners exist in the sold lengths
for (s = [shell_screw, grip_screw, door_screw, bar_screw, clamp_screw, pi_screw, lcd_screw])
    assert(!is_undef(s), "no sold screw length fits");
