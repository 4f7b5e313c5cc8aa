//! The profile parser never panics: random bytes, random text, and text shaped like a
//! profile file (headers, notes, numbers, NaN, inf, huge and tiny values) either parse or
//! give a ProfileError. Whatever parses is then pushed through validation, the span check,
//! resampling, Z2, the report and the geometry queries, which must not panic either.
//!
//! 4 strategies × 2000 cases each (CASES). Measured once: random bytes and random text are
//! all refused, the profile-shaped lines almost all, and about half of the monotone files
//! parse and go through the downstream code.

use proptest::prelude::*;
use shearbox::joints::{Datum, parse_profile, parse_profile_bytes, roughness_report, to_csv};

const CASES: u32 = 2000;

fn exercise(text_or_bytes: Result<shearbox::joints::Profile, shearbox::joints::ProfileError>) {
    let Ok(p) = text_or_bytes else { return };
    assert!(p.points.len() >= 2);
    assert!(p.points.windows(2).all(|w| w[0].0 < w[1].0));
    let _ = p.validate();
    let _ = p.validate_span(100.0);
    let _ = p.resample(0.5);
    let _ = roughness_report(&p);
    for x in [p.x_first_mm(), p.x_last_mm(), 0.0, 50.0, -1e300, f64::NAN] {
        let _ = (p.height_at(x), p.slope_at(x), p.unit_normal_at(x));
    }
    let _ = p.normalised(Datum::MeanZero);
    let _ = p.normalised(Datum::MinZero);
    let _ = p.trace_length_mm();
    // What parses and is written back parses again to the same number of points.
    let again = parse_profile(&to_csv(&p, &[]), "round trip");
    if let Ok(q) = again {
        assert_eq!(q.points.len(), p.points.len());
    }
}

fn number() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<f64>().prop_map(|v| v.to_string()),
        (-1000i32..1000).prop_map(|v| format!("{}", v as f64 * 0.5)),
        Just("NaN".to_string()),
        Just("inf".to_string()),
        Just("-inf".to_string()),
        Just("1e308".to_string()),
        Just("-1e308".to_string()),
        Just("1e-320".to_string()),
        Just(String::new()),
        "[-+0-9.eE]{1,12}",
    ]
}

fn line() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => (number(), number()).prop_map(|(a, b)| format!("{a},{b}")),
        1 => (number(), number()).prop_map(|(a, b)| format!("{a} \t {b}")),
        1 => (number(), number(), number()).prop_map(|(a, b, c)| format!("{a},{b},{c}")),
        1 => "# (name|source|sampling_mm|note): [ -~]{0,20}".prop_map(|s| s),
        1 => Just("x_mm,y_mm".to_string()),
        1 => Just(String::new()),
        1 => "[ -~]{0,30}",
    ]
}

/// Increasing x with steps from one ulp to astronomically large, heights of any size:
/// files that mostly parse, so the geometry and roughness code downstream is exercised.
/// A step is a length in mm, scaled up once x is huge so it is not absorbed; `None` is
/// one ulp (the closest two x can be).
fn monotone_file() -> impl Strategy<Value = String> {
    let step = prop_oneof![
        40 => (0.01f64..5.0).prop_map(Some),
        1 => Just(None),
        1 => Just(Some(1e300)),
        1 => (1e-9f64..1e-6).prop_map(Some),
    ];
    let height = prop_oneof![
        8 => -10.0f64..10.0,
        1 => Just(1e300),
        1 => Just(-1e300),
        1 => Just(0.0),
    ];
    (
        -1e6f64..1e6,
        proptest::collection::vec((step, height), 1..120),
    )
        .prop_map(|(x0, rows)| {
            let mut x = x0;
            let mut s = String::from("# name: fuzz\nx_mm,y_mm\n");
            for (step, y) in rows {
                s.push_str(&format!("{x:e},{y:e}\n"));
                x = match step {
                    Some(dx) => x + dx * (x.abs() * 1e-12).max(1.0),
                    None if x >= 0.0 => f64::from_bits(x.to_bits() + 1),
                    None => f64::from_bits(x.to_bits() - 1),
                };
            }
            s
        })
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: CASES,
        // Integration tests have no lib.rs beside them for proptest's regression files.
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..512)) {
        exercise(parse_profile_bytes(&bytes, "fuzz"));
    }

    #[test]
    fn random_text_never_panics(text in "\\PC{0,400}") {
        exercise(parse_profile(&text, "fuzz"));
    }

    #[test]
    fn profile_shaped_text_never_panics(
        lines in proptest::collection::vec(line(), 0..60),
        crlf in any::<bool>(),
        bom in any::<bool>(),
    ) {
        let sep = if crlf { "\r\n" } else { "\n" };
        let mut text = if bom { "\u{feff}".to_string() } else { String::new() };
        text.push_str(&lines.join(sep));
        exercise(parse_profile(&text, "fuzz"));
    }

    #[test]
    fn monotone_files_never_panic_downstream(text in monotone_file()) {
        exercise(parse_profile(&text, "fuzz"));
    }
}

/// Monotone rows of finite numbers always parse: the fuzz above is not just rejecting all.
#[test]
fn well_formed_rows_parse() {
    let text: String = (0..50)
        .map(|i| format!("{},{}\n", i as f64 * 0.5, (i % 7) as f64))
        .collect();
    assert_eq!(parse_profile(&text, "ok").unwrap().points.len(), 50);
}
