#pragma once
// When a joint counts as on its limit, for every controller-side judgement of
// limits (the active controller's unloading and pushes, the held contacts).

namespace palpate::control {

/// Closer than this to a limit, a joint is on it, rad: Bullet's limit
/// constraint lets it in by about this much.
inline constexpr double kOnLimit_rad = 0.01;

}  // namespace palpate::control
