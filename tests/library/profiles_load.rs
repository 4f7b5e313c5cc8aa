//! Good and bad profile files side by side (tests/profiles/good, tests/profiles/bad): good
//! ones load and span the specimen, bad ones are refused with the error that names the
//! file, the line, the field, the value and what is allowed.

use std::path::PathBuf;

use shearbox::joints::{ProfileError, load_profile, load_profile_for_specimen, parse_profile};

fn fixture(kind: &str, name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/profiles")
        .join(kind)
        .join(name)
}

fn bad(name: &str) -> (ProfileError, String) {
    let path = fixture("bad", name);
    let err = load_profile_for_specimen(&path, 100.0).expect_err(name);
    let message = err.to_string();
    assert!(
        message.contains(&path.display().to_string()),
        "{name}: the message does not name the file: {message}"
    );
    (err, message)
}

#[test]
fn non_increasing_x_names_line_value_and_bound() {
    let (err, msg) = bad("non_increasing.csv");
    match err {
        ProfileError::NotIncreasing {
            line,
            value,
            previous,
            previous_line,
            ..
        } => {
            assert_eq!((line, value, previous, previous_line), (6, 0.9, 1.0, 5));
        }
        other => panic!("wrong error {other:?}"),
    }
    assert!(msg.contains(":6:") && msg.contains("x_mm = 0.9") && msg.contains("x_mm > 1"));
}

#[test]
fn repeated_x_is_not_increasing() {
    let (err, _) = bad("duplicate_x.csv");
    assert!(matches!(err, ProfileError::NotIncreasing { line: 4, value, .. } if value == 0.5));
}

#[test]
fn nan_and_infinity_are_refused_with_field() {
    let (err, msg) = bad("nan.csv");
    assert_eq!(
        err,
        ProfileError::OutOfRange {
            file: fixture("bad", "nan.csv").display().to_string(),
            line: 3,
            field: "y_mm".into(),
            value: "NaN".into(),
        }
    );
    assert!(msg.contains("a finite number"));
    let (err, _) = bad("infinite.csv");
    assert!(
        matches!(err, ProfileError::OutOfRange { line: 4, ref field, ref value, .. }
        if field == "x_mm" && value == "inf")
    );
    // A height of 10³⁰⁰ mm is a unit mix-up, and its slopes would overflow Z2.
    let path = std::env::temp_dir().join(format!("shearbox-huge-{}.csv", std::process::id()));
    std::fs::write(&path, "x_mm,y_mm\n0,0\n50,1e300\n100,0\n").unwrap();
    let err = shearbox::joints::load_profile(&path).unwrap_err();
    let _ = std::fs::remove_file(&path);
    assert!(
        matches!(err, ProfileError::OutOfRange { line: 3, ref field, .. } if field == "y_mm"),
        "{err}"
    );
}

#[test]
fn one_point_and_no_point_are_too_few() {
    let (err, msg) = bad("one_point.csv");
    assert!(matches!(err, ProfileError::TooFewPoints { count: 1, .. }));
    assert!(msg.contains("at least 2 points"));
    let (err, _) = bad("empty.csv");
    assert!(matches!(err, ProfileError::TooFewPoints { count: 0, .. }));
}

#[test]
fn too_short_says_how_far_it_reaches() {
    let path = fixture("bad", "too_short.csv");
    // It is a valid profile, only not long enough for a 100 mm specimen.
    let p = load_profile(&path).unwrap();
    assert_eq!(p.name, "half a specimen");
    p.validate_span(50.0).unwrap();
    let (err, msg) = bad("too_short.csv");
    match err {
        ProfileError::TooShort {
            length_mm,
            reaches_mm,
            short_mm,
            ..
        } => assert_eq!((length_mm, reaches_mm, short_mm), (100.0, 50.0, 50.0)),
        other => panic!("wrong error {other:?}"),
    }
    assert!(
        msg.contains("[0, 100]") && msg.contains("reaches only x = 50 mm"),
        "{msg}"
    );
    // The in-memory check names the profile instead of a file.
    let e = p.validate_span(100.0).unwrap_err().to_string();
    assert!(e.contains("<profile half a specimen>"), "{e}");
}

#[test]
fn malformed_fields_and_headers() {
    let (err, msg) = bad("not_a_number.csv");
    assert!(
        matches!(err, ProfileError::NotANumber { line: 3, ref field, ref value, .. }
        if field == "y_mm" && value == "abc")
    );
    assert!(msg.contains("allowed: a decimal number"));

    let (err, _) = bad("three_columns.csv");
    assert!(matches!(
        err,
        ProfileError::FieldCount {
            line: 2,
            found: 3,
            ..
        }
    ));

    let (err, msg) = bad("bad_sampling.csv");
    assert!(
        matches!(err, ProfileError::BadHeader { line: 1, ref field, ref value, .. }
        if field == "sampling_mm" && value == "-0.5")
    );
    assert!(msg.contains("> 0"), "{msg}");

    let (err, _) = bad("duplicate_name.csv");
    assert!(matches!(err, ProfileError::BadHeader { line: 2, ref field, .. } if field == "name"));

    let (err, _) = bad("not_utf8.csv");
    assert!(matches!(
        err,
        ProfileError::NotUtf8 {
            line: 1,
            byte: 0,
            ..
        }
    ));
}

#[test]
fn missing_file_is_an_io_error() {
    let err = load_profile(&fixture("bad", "does_not_exist.csv")).unwrap_err();
    assert!(matches!(err, ProfileError::Io { .. }));
    assert!(err.to_string().contains("does_not_exist.csv"));
}

#[test]
fn every_bad_fixture_is_refused() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/profiles/bad");
    let mut n = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        assert!(
            load_profile_for_specimen(&path, 100.0).is_err(),
            "{} was accepted",
            path.display()
        );
        n += 1;
    }
    assert!(n >= 12);
}

#[test]
fn plain_user_csv_without_header() {
    let p = load_profile_for_specimen(&fixture("good", "plain_no_header.csv"), 100.0).unwrap();
    assert_eq!(p.name, "plain_no_header");
    assert!(p.source.starts_with("user file ") && p.source.ends_with("plain_no_header.csv"));
    assert_eq!(p.points.len(), 401);
    assert_eq!(p.points[0], (10.0, -0.2));
    assert_eq!(p.sampling_mm, 0.25); // the mean spacing
    assert_eq!(p.length_mm(), 100.0);
}

#[test]
fn whitespace_separated_with_a_comment() {
    let p = load_profile_for_specimen(&fixture("good", "whitespace_separated.csv"), 100.0).unwrap();
    assert_eq!(p.points.len(), 101);
    assert_eq!(p.points[3], (3.0, 0.2));
}

#[test]
fn bom_crlf_spaces_and_free_notes() {
    let p = load_profile_for_specimen(&fixture("good", "crlf_with_header.csv"), 100.0).unwrap();
    assert_eq!(p.name, "crlf");
    assert_eq!(p.source, "test fixture with BOM and CRLF");
    assert_eq!(p.sampling_mm, 2.0);
    assert_eq!(p.points[0], (-5.0, 0.0));
    assert_eq!(p.points[1], (-3.0, 0.5));
    assert_eq!(p.length_mm(), 110.0);
}

#[test]
fn every_good_fixture_loads() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/profiles/good");
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let p = load_profile_for_specimen(&path, 100.0)
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        p.validate().unwrap();
    }
}

#[test]
fn column_row_is_optional_and_x_y_is_accepted() {
    let a = parse_profile("x,y\n0,1\n1,2\n", "a").unwrap();
    let b = parse_profile("0,1\n1,2\n", "b").unwrap();
    assert_eq!(a.points, b.points);
    // A column row anywhere but first is a malformed point.
    assert!(matches!(
        parse_profile("0,1\nx_mm,y_mm\n1,2\n", "c"),
        Err(ProfileError::NotANumber { line: 2, .. })
    ));
}
