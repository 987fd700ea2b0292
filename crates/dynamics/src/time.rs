//! Launch epochs (UTC) and Greenwich sidereal angle.
//!

use crate::error::DynamicsError;

/// A UTC instant, stored as a Julian date split in two parts for precision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Epoch {
    /// Julian day number at 0h UTC of the calendar date (ends in .5).
    jd0: f64,
    /// Seconds of the UTC day.
    seconds_of_day: f64,
}

impl Epoch {
    /// From a Gregorian UTC calendar date and time. Leap seconds are not represented (a
    /// `second` of 60 is rejected): UT1 - UTC is below 0.9 s and is neglected.
    pub fn from_utc(
        year: i32,
        month: u32,
        day: u32,
        hour: u32,
        minute: u32,
        second: f64,
    ) -> Result<Self, DynamicsError> {
        if !(1..=12).contains(&month) {
            return Err(DynamicsError::InvalidEpoch(format!(
                "month {month} is not in 1..=12"
            )));
        }
        let dim = days_in_month(year, month);
        if day < 1 || day > dim {
            return Err(DynamicsError::InvalidEpoch(format!(
                "day {day} is not in 1..={dim} for {year}-{month:02}"
            )));
        }
        if hour > 23 || minute > 59 || !(0.0..60.0).contains(&second) {
            return Err(DynamicsError::InvalidEpoch(format!(
                "time {hour:02}:{minute:02}:{second} is not a valid UTC time of day"
            )));
        }
        // Fliegel & Van Flandern (1968) integer algorithm for the Julian day number at noon.
        let (y, m, d) = (year as i64, month as i64, day as i64);
        let a = (m - 14) / 12;
        let jdn = (1461 * (y + 4800 + a)) / 4 + (367 * (m - 2 - 12 * a)) / 12
            - (3 * ((y + 4900 + a) / 100)) / 4
            + d
            - 32075;
        Ok(Self {
            jd0: jdn as f64 - 0.5,
            seconds_of_day: hour as f64 * 3600.0 + minute as f64 * 60.0 + second,
        })
    }

    /// Julian date (UTC), days.
    pub fn julian_date(&self) -> f64 {
        self.jd0 + self.seconds_of_day / 86_400.0
    }

    /// Days since J2000.0 (JD 2451545.0), UTC.
    pub fn days_since_j2000(&self) -> f64 {
        (self.jd0 - 2_451_545.0) + self.seconds_of_day / 86_400.0
    }

    /// Seconds since the Unix epoch 1970-01-01T00:00:00Z (leap seconds not counted, as in
    /// POSIX time).
    pub fn unix_seconds(&self) -> f64 {
        (self.jd0 - 2_440_587.5) * 86_400.0 + self.seconds_of_day
    }

    /// Nanoseconds since the Unix epoch, for log timestamps. Negative before 1970 is clamped to 0.
    pub fn unix_nanos(&self) -> u64 {
        let s = self.unix_seconds();
        if s <= 0.0 {
            0
        } else {
            (s * 1e9).round() as u64
        }
    }

    /// This epoch plus `seconds`.
    pub fn plus_seconds(&self, seconds: f64) -> Self {
        let total = self.seconds_of_day + seconds;
        let days = (total / 86_400.0).floor();
        Self {
            jd0: self.jd0 + days,
            seconds_of_day: total - days * 86_400.0,
        }
    }

    /// Calendar parts (year, month, day, hour, minute, second), UTC.
    pub fn to_utc(&self) -> (i32, u32, u32, u32, u32, f64) {
        // Inverse of Fliegel & Van Flandern.
        let jdn = (self.jd0 + 0.5).round() as i64;
        let l = jdn + 68569;
        let n = 4 * l / 146097;
        let l = l - (146097 * n + 3) / 4;
        let i = 4000 * (l + 1) / 1461001;
        let l = l - 1461 * i / 4 + 31;
        let j = 80 * l / 2447;
        let day = l - 2447 * j / 80;
        let l = j / 11;
        let month = j + 2 - 12 * l;
        let year = 100 * (n - 49) + i + l;
        let s = self.seconds_of_day;
        let hour = (s / 3600.0).floor();
        let minute = ((s - hour * 3600.0) / 60.0).floor();
        let second = s - hour * 3600.0 - minute * 60.0;
        (
            year as i32,
            month as u32,
            day as u32,
            hour as u32,
            minute as u32,
            second,
        )
    }

    /// ISO 8601 text, e.g. `2026-03-20T09:00:00Z`.
    pub fn to_iso8601(&self) -> String {
        let (y, mo, d, h, mi, s) = self.to_utc();
        format!("{y:04}-{mo:02}-{d:02}T{h:02}:{mi:02}:{s:06.3}Z")
    }

    /// Greenwich mean sidereal angle theta_G, rad in (-pi, pi] (Table 3).
    ///
    /// IAU 1982 GMST expression (Aoki et al. 1982, "The new definition of universal time",
    /// A&A 105, 359), in the degree form of Vallado, *Fundamentals of Astrodynamics and
    /// Applications*, 4th ed., eq. (3-47) and Meeus, *Astronomical Algorithms*, eq. (12.4):
    ///
    /// ```text
    /// theta_G = 280.46061837 + 360.98564736629 d + 0.000387933 T^2 - T^3 / 38710000  (deg)
    /// ```
    ///
    /// with d the UT1 days since J2000.0 and T = d / 36525. UT1 is taken equal to UTC
    /// (|UT1 - UTC| < 0.9 s, i.e. < 0.004 deg). theta_G is measured from the mean equinox of
    /// date, so the ECI frame is the mean equator and equinox of date.
    pub fn gmst_rad(&self) -> f64 {
        // Split d = d_int + f to keep the 360 d term exact: d_int = jd0 - 2451545 is a
        // half-integer (exact in f64), f the fraction of the UTC day.
        let d_int = self.jd0 - 2_451_545.0;
        let f = self.seconds_of_day / 86_400.0;
        let d = d_int + f;
        let t = d / 36_525.0;
        let turns_deg = (d_int.rem_euclid(1.0) + f) * 360.0; // 360 d mod 360
        let deg = 280.460_618_37 + turns_deg + 0.985_647_366_29 * d + 0.000_387_933 * t * t
            - t * t * t / 38_710_000.0;
        crate::wrap::wrap_pi(deg.to_radians())
    }
}

fn days_in_month(year: i32, month: u32) -> u32 {
    match month {
        1 | 3 | 5 | 7 | 8 | 10 | 12 => 31,
        4 | 6 | 9 | 11 => 30,
        _ => {
            let leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
            if leap { 29 } else { 28 }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn j2000_is_jd_2451545() {
        // J2000.0 = 2000-01-01T12:00:00 TT; as a UTC calendar instant its JD is 2451545.0.
        let e = Epoch::from_utc(2000, 1, 1, 12, 0, 0.0).unwrap();
        assert_eq!(e.julian_date(), 2_451_545.0);
        assert_eq!(e.unix_seconds(), 946_728_000.0);
    }

    #[test]
    fn validate_gmst_vallado_example_3_5() {
        // Vallado, Fundamentals of Astrodynamics and Applications, 4th ed., Example 3-5:
        // 1992-08-20 12:14:00 UT1 -> GMST = 152.578787810 deg (IAU 1982). Tolerance 1e-6 deg
        // (the example prints 9 decimals; f64 rounding of the 360.98 d term is ~1e-9 deg).
        let e = Epoch::from_utc(1992, 8, 20, 12, 14, 0.0).unwrap();
        let got = e.gmst_rad().to_degrees();
        let expected = 152.578_787_810;
        assert!(
            (got - expected).abs() < 1e-6,
            "GMST expected {expected} deg, got {got} deg, threshold 1e-6 deg"
        );
    }

    #[test]
    fn validate_gmst_meeus_example_12a_and_12b() {
        // Meeus, Astronomical Algorithms, 2nd ed., Example 12.a: 1987-04-10 0h UT ->
        // GMST 13h10m46.3668s = 197.693195 deg; Example 12.b: 1987-04-10 19:21:00 UT ->
        // 8h34m57.0896s = 128.737873 deg. Tolerance 1e-5 deg (Meeus rounds to 1e-4 s = 4e-7 deg).
        for ((h, mi), expected) in [((0, 0), 197.693_195), ((19, 21), 128.737_873)] {
            let e = Epoch::from_utc(1987, 4, 10, h, mi, 0.0).unwrap();
            let got = e.gmst_rad().to_degrees().rem_euclid(360.0);
            assert!(
                (got - expected).abs() < 1e-5,
                "GMST at {h}:{mi} expected {expected} deg, got {got} deg, threshold 1e-5 deg"
            );
        }
    }

    #[test]
    fn gmst_range_and_rate() {
        // Range (-pi, pi] and the sidereal rate: one solar day advances theta_G by
        // 0.98564736629 deg (mod 360), i.e. omega_E = 7.2921159e-5 rad/s within 1e-11.
        let e = Epoch::from_utc(2026, 3, 20, 9, 0, 0.0).unwrap();
        for k in 0..200 {
            let g = e.plus_seconds(k as f64 * 3_571.0).gmst_rad();
            assert!(
                g > -std::f64::consts::PI && g <= std::f64::consts::PI,
                "theta_G {g} rad outside (-pi, pi]"
            );
        }
        let dt = 100.0;
        let rate = crate::wrap::wrap_pi(e.plus_seconds(dt).gmst_rad() - e.gmst_rad()) / dt;
        assert!(
            (rate - 7.292_115_9e-5).abs() < 1e-11,
            "rate expected 7.2921159e-5 rad/s, got {rate}, threshold 1e-11"
        );
    }

    #[test]
    fn calendar_round_trip_and_rollover() {
        let e = Epoch::from_utc(2024, 2, 29, 23, 59, 30.0).unwrap();
        let later = e.plus_seconds(45.0);
        assert_eq!(later.to_utc(), (2024, 3, 1, 0, 0, 15.0));
        assert!(Epoch::from_utc(2023, 2, 29, 0, 0, 0.0).is_err());
        assert!(Epoch::from_utc(2023, 13, 1, 0, 0, 0.0).is_err());
    }
}
