#pragma once
// How the touch planners' touch is made and chosen (touch_planner.hpp): the
// scene's `exploration.touch` keys, one per field.

namespace palpate::experiment {

struct TouchOptions {
  /// Gap between the hand and the region's box before and after each touch, m; > 0.
  double clearance_m = 0.02;
  /// How far the palm goes on along the approach after the first touch, so
  /// that more links than the first reach the surface, m; ≥ 0.
  double press_m = 0.03;
  /// The stroke along the surface after the press runs until the pressed
  /// links leave the region's box, at most this far, m; ≥ 0.
  double stroke_m = 0.25;
  /// The stroke also ends once the hand has gone this far along it touching
  /// nothing (off the object's surface: the next touch starts sooner), m; > 0.
  double stroke_off_contact_m = 0.02;
  /// The palm's yaw about the approach is drawn in [−max_yaw_rad, max_yaw_rad]; ≥ 0.
  double max_yaw_rad = 0.785;
  /// The approach's angle from straight down is drawn uniformly in
  /// [0, max_tilt_rad]; in [0, 1.2].
  double max_tilt_rad = 0.6;
  /// Draws per touch before the planner gives up (the arm then holds), > 0.
  int max_draws = 50;
  /// next-best-touch: approaches drawn and scored per touch, in [1, max_draws].
  int candidates = 40;
  /// next-best-touch: voxel edge of the planner's occupancy map, m; in [0.002, 0.05].
  double map_resolution_m = 0.01;
  /// next-best-touch: a candidate's score is divided by 1 + (distance from
  /// the palm to its entry) / travel_scale_m, so that of two equal
  /// candidates the nearer wins; > 0.
  double travel_scale_m = 0.3;
  /// Fractions of the arm's speed (its travel speed) for the descent where
  /// the object may be, the press and the stroke, in (0, 1]: a link that
  /// meets the surface faster strikes it harder. At the shipped scenes'
  /// 0.2 m/s: 2.5, 2.5 and 5 cm/s.
  double descent_speed_fraction = 0.125;
  double press_speed_fraction = 0.125;
  double stroke_speed_fraction = 0.25;
  /// With a plunge posture (TouchKinematics::plunge_posture): the share of
  /// drawn approaches that are plunges, in [0, 1].
  double plunge_fraction = 0.3;
  /// The share of the other draws that are side touches: the fingers
  /// hanging down, the palm's face toward a horizontal approach, pressed on
  /// and stroked up (an object's sides); in [0, 1].
  double side_fraction = 0.3;
  /// How long a plunge waits where it touched while the hand opens, s; ≥ 0.
  double plunge_open_s = 1.5;
  /// After opening on something, a plunge turns the hand this far about its
  /// approach (about the lead), so that the links pressed on the walls sweep
  /// them as Exp 2's quarter turn does, rad; in [0, π]; 0: no turn. The turn
  /// runs at plunge_turn_speed_fraction of the arm's angular speed (at the
  /// shipped scenes' 1 rad/s: 0.25 rad/s).
  double plunge_turn_rad = 0.8;
  double plunge_turn_speed_fraction = 0.25;

  /// Throws core::OptionError naming the bad field ("TouchOptions::stroke_m").
  void validate() const;
};

}  // namespace palpate::experiment
