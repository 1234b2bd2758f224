//! Every scene shipped in `scenes/` loads and passes validation.

#[test]
fn every_shipped_scene_loads() {
    let mut count = 0;
    for entry in std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes")).unwrap() {
        let p = entry.unwrap().path();
        if p.extension().is_some_and(|e| e == "ron") {
            benchdragon::scene::load_scene(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            count += 1;
        }
    }
    assert!(count >= 2);
}

#[test]
fn question_two_scene_finds_the_contact_to_a_microsecond() {
    let p = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/q2_collision.ron");
    let scene = benchdragon::scene::load_scene(std::path::Path::new(p)).unwrap();
    let report = benchdragon::run::run_analytic(&scene).unwrap();
    let c = report.contact.expect("a contact");
    assert!((c.time - 412.473838).abs() < 1e-6, "{}", c.time);
    assert_eq!(c.boards, (1, 9));
}
