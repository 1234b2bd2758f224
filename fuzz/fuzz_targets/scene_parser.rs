//! Fuzzes the scene parser and checker: any UTF-8 text must either load or
//! be refused with an error naming the file, never panic or hang.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Err(e) = benchdragon::scene::parse_scene(text, "fuzz.ron") {
            assert!(e.to_string().starts_with("fuzz.ron:"), "{e}");
        }
    }
});
