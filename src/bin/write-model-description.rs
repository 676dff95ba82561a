//! Writes `modelDescription/modelDescription.xml` from the variable table.
//!
//! Usage: `cargo run --bin write-model-description [OUTPUT]` (default output:
//! `modelDescription/modelDescription.xml` under the crate root; then also `docs/variables.md`),
//! or `cargo run --bin write-model-description -- --fmi3 OUTPUT`: the FMI 3.0 model
//! description of `ElectricShip-fmi3.fmu` from the same table (`scripts/build-fmu` writes it
//! at every build; it is not committed).
//! The committed files must
//! equal what this writes; `tests/model_description.rs` checks it.

use std::path::PathBuf;

fn main() {
    if std::env::args().skip(1).any(|a| a == "-h" || a == "--help") {
        println!(
            "write-model-description [OUTPUT]: writes the FMU's model description from the variable table\n\
             to OUTPUT (default: modelDescription/modelDescription.xml under the crate root, and then also\n\
             docs/variables.md). Run it as: cargo run --bin write-model-description [OUTPUT]\n\
             write-model-description --fmi3 OUTPUT: the FMI 3.0 model description (ElectricShip-fmi3.fmu) to OUTPUT"
        );
        return;
    }
    let args: Vec<std::ffi::OsString> = std::env::args_os().skip(1).collect();
    if args.first().is_some_and(|a| a == "--fmi3") {
        let Some(out) = args.get(1).map(PathBuf::from) else {
            eprintln!("write-model-description: --fmi3 needs an OUTPUT path");
            std::process::exit(2);
        };
        write(&out, &electric_ship::fmi3::xml::model_description());
        return;
    }
    let out = std::env::args_os()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("modelDescription/modelDescription.xml"));
    write(&out, &electric_ship::fmi::xml::model_description());
    // The variable reference beside it, only when writing the committed file.
    if std::env::args_os().nth(1).is_none() {
        let md = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("docs/variables.md");
        if let Err(e) = std::fs::write(&md, electric_ship::fmi::xml::variables_markdown()) {
            eprintln!("write-model-description: cannot write {}: {e}", md.display());
            std::process::exit(1);
        }
        println!("wrote {}", md.display());
    }
}

/// Writes `xml` to `out` (creating its directory), or exits with the reason.
fn write(out: &std::path::Path, xml: &str) {
    if let Some(dir) = out.parent() {
        if let Err(e) = std::fs::create_dir_all(dir) {
            eprintln!("write-model-description: cannot create {}: {e}", dir.display());
            std::process::exit(1);
        }
    }
    if let Err(e) = std::fs::write(out, xml) {
        eprintln!("write-model-description: cannot write {}: {e}", out.display());
        std::process::exit(1);
    }
    println!("wrote {}", out.display());
}
