//! The generated modelDescription.xml of the default vehicle is kept under `modelDescription/` for review;
//! this test fails when the generated XML changes without the snapshot being updated
//! (`UPDATE_SNAPSHOTS=1 cargo test --release --test fmu_model_description` rewrites it).

use wheelload::fmu::package;
use wheelload::fmu::resources::ResourceFiles;
use wheelload::model::vehicle::Vehicle;

#[test]
fn default_vehicle_model_description_matches_the_reviewed_snapshot() {
    let v = Vehicle::default_car();
    let files = ResourceFiles::for_vehicle(&v, None).unwrap();
    let desc = format!("{}: full-vehicle wheel-centre loads (wheelload)", v.params.name);
    let (xml, guid, n, _) = package::describe(&files, "wheelload", &desc, v.params.solver.step).unwrap();
    // The generation time is the one attribute that changes from one export to the next: kept at a fixed instant.
    let at = xml.find("generationDateAndTime=\"").unwrap() + "generationDateAndTime=\"".len();
    let stamp = &xml[at..at + xml[at..].find('"').unwrap()];
    assert!(chrono::DateTime::parse_from_rfc3339(stamp).is_ok(), "generationDateAndTime {stamp}");
    let xml = xml.replacen(stamp, "2026-01-01T00:00:00Z", 1);
    assert!(xml.contains(&guid) && n > 200, "{n} variables");
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription/wheelload.xml");
    if std::env::var("UPDATE_SNAPSHOTS").is_ok() {
        std::fs::write(&path, &xml).unwrap();
    }
    let snapshot = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        snapshot == xml,
        "modelDescription/wheelload.xml differs from the generated XML: review the change, then run \
         UPDATE_SNAPSHOTS=1 cargo test --release --test fmu_model_description"
    );
}
