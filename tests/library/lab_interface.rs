//! The one lab interface (issue 13): every laboratory test is a state that `advance`
//! loads record by record. However the calls are cut, and through a checkpoint written
//! to JSON and read back mid-test, a test ends with exactly the numbers of one driven
//! straight through: records, summary and step count bit for bit (only the wall-clock
//! seconds differ).

use shearbox::assets::{DEFAULT_MATERIAL, material};
use shearbox::labs::Lab;
use shearbox::labs::biaxial::BiaxialSpec;
use shearbox::labs::brazilian::BrazilianSpec;
use shearbox::labs::common::{SampleSpec, Silent};
use shearbox::labs::lab::{LabOutcome, LabSpec, LabTest};
use shearbox::labs::uniaxial::UniaxialSpec;

/// Samples of a few hundred coarse disks loaded ten times faster than the study's: the
/// interface, not the rock, is under test.
fn specs() -> Vec<LabSpec> {
    let m = material(DEFAULT_MATERIAL).unwrap();
    let sample = SampleSpec {
        width_mm: 6.0,
        height_mm: 12.0,
        dmin_mm: 0.4,
        dmax_mm: 0.6,
        porosity: 0.16,
        seed: 4,
    };
    let mut uniaxial = UniaxialSpec::study(m.clone(), 4);
    uniaxial.sample = sample;
    uniaxial.platen_velocity_m_s = 0.5;
    let mut brazilian = BrazilianSpec::standard(m, 4);
    brazilian.diameter_mm = 8.0;
    brazilian.dmin_mm = 0.4;
    brazilian.dmax_mm = 0.6;
    brazilian.platen_velocity_m_s = 0.2;
    vec![
        LabSpec::Uniaxial(uniaxial.clone()),
        LabSpec::Brazilian(brazilian),
        LabSpec::Biaxial(BiaxialSpec {
            base: uniaxial,
            confining_stress_mpa: 2.0,
        }),
    ]
}

/// The outcome as JSON with the wall-clock seconds taken out.
fn numbers(o: &LabOutcome) -> serde_json::Value {
    let mut v = serde_json::to_value(o).unwrap();
    v.as_object_mut().unwrap().remove("wall_seconds");
    v
}

#[test]
fn a_test_cut_anywhere_and_checkpointed_ends_as_one_run_straight_through() {
    for spec in specs() {
        let straight = spec.run(&mut Silent).unwrap();
        let mut test = LabTest::prepare(&spec).unwrap();
        // A few single records, then a checkpoint through JSON, then blocks of steps
        // that end mid-way between records.
        for _ in 0..3 {
            assert!(!test.advance(0).unwrap());
        }
        let text = serde_json::to_string(&test).unwrap();
        let mut test: LabTest = serde_json::from_str(&text).unwrap();
        while !test.advance(7_777).unwrap() {}
        let cut = test.result();
        assert_eq!(cut.kind(), spec.kind());
        let records = match &straight {
            LabOutcome::Uniaxial(r) => r.records.len(),
            LabOutcome::Brazilian(r) => r.records.len(),
            LabOutcome::Biaxial(r) => r.records.len(),
        };
        assert!(records > 10, "{:?}: {records} records", spec.kind());
        assert_eq!(numbers(&cut), numbers(&straight), "{:?}", spec.kind());
        // Its spec is the one it was prepared from (a batch run refuses a checkpoint of
        // another spec by it).
        assert_eq!(test.spec(), spec);
    }
}
