#pragma once
// Unit conversions that appear across the program. Train speeds are km/h in files, reports and
// the editor, m/s in memory.

namespace catenary {

inline constexpr double kKmPerHourPerMetrePerSecond = 3.6;

constexpr double kmPerHourFromMetresPerSecond(double metresPerSecond) {
    return metresPerSecond * kKmPerHourPerMetrePerSecond;
}

constexpr double metresPerSecondFromKmPerHour(double kmPerHour) {
    return kmPerHour / kKmPerHourPerMetrePerSecond;
}

} // namespace catenary
