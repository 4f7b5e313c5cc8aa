//! Reusable pieces of the run screen.

pub mod particles;
pub mod plot;

/// A number for an axis label or a panel: few digits, no exponent for everyday magnitudes.
/// A value that rounds to zero reads without a sign.
pub fn short_number(v: f64) -> String {
    let a = v.abs();
    let s = if a >= 100.0 {
        format!("{v:.0}")
    } else if a >= 10.0 {
        format!("{v:.1}")
    } else if a >= 0.1 || a == 0.0 {
        format!("{v:.2}")
    } else {
        format!("{v:.3}")
    };
    plot::without_negative_zero(s)
}

/// Seconds as `1h 02m`, `2m 05s` or `45s`.
pub fn duration(seconds: f64) -> String {
    if !seconds.is_finite() || seconds < 0.0 {
        return "—".to_string();
    }
    let s = seconds.round() as u64;
    match s {
        0..60 => format!("{s}s"),
        60..3600 => format!("{}m {:02}s", s / 60, s % 60),
        _ => format!("{}h {:02}m", s / 3600, (s % 3600) / 60),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn durations_read_naturally() {
        assert_eq!(duration(45.2), "45s");
        assert_eq!(duration(125.0), "2m 05s");
        assert_eq!(duration(3720.0), "1h 02m");
        assert_eq!(duration(f64::NAN), "—");
    }

    #[test]
    fn numbers_keep_few_digits() {
        assert_eq!(short_number(2.3456), "2.35");
        assert_eq!(short_number(12.345), "12.3");
        assert_eq!(short_number(0.0123), "0.012");
        assert_eq!(short_number(0.0), "0.00");
        assert_eq!(short_number(-0.0), "0.00");
        assert_eq!(short_number(-0.0002), "0.000");
        assert_eq!(short_number(-0.002), "-0.002");
    }
}
