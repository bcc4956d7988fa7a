// Unit conversions at the edges: the engine works in SI; files and command lines speak the
// units their users do (r/min for wheels and motors).
#pragma once

#include <numbers>

namespace bpm {

// r/min -> rad/s (2 pi / 60), in this order of operations so that every caller gets the same bits.
constexpr double RpmToRadPerSecond(double rpm) { return rpm * 2.0 * std::numbers::pi / 60.0; }
constexpr double DegreesToRadians(double deg) { return deg * std::numbers::pi / 180.0; }
constexpr double RadiansToDegrees(double rad) { return rad * 180.0 / std::numbers::pi; }

}  // namespace bpm
