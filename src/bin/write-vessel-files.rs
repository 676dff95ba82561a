//! Writes the vessel files of the three presets, `vessels/*.ssv` (SSP 1.0 parameter sets,
//! docs/vessel-file.md), from the Rust presets (`electric_ship::fmi::vessel_file`).
//!
//! Usage: `cargo run --bin write-vessel-files [DIR]` (default: `vessels/` under the crate root).
//! The committed files must equal what this writes; `tests/vessel_files.rs` checks it.

use std::path::PathBuf;

use electric_ship::fmi::vessel_file::{ssv, SHIPPED};

fn main() {
    if std::env::args().skip(1).any(|a| a == "-h" || a == "--help") {
        println!(
            "write-vessel-files [DIR]: writes the vessel files of the presets (arcticaborg.ssv, kvlcc2.ssv,\n\
             dp_vessel.ssv) to DIR (default: vessels/ under the crate root). Run it as:\n\
             cargo run --bin write-vessel-files [DIR]"
        );
        return;
    }
    let dir = std::env::args_os()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("vessels"));
    if let Err(e) = std::fs::create_dir_all(&dir) {
        eprintln!("write-vessel-files: cannot create {}: {e}", dir.display());
        std::process::exit(1);
    }
    for s in SHIPPED {
        let path = dir.join(s.file);
        if let Err(e) = std::fs::write(&path, ssv(s)) {
            eprintln!("write-vessel-files: cannot write {}: {e}", path.display());
            std::process::exit(1);
        }
        println!("wrote {}", path.display());
    }
}
