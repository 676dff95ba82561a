//! The table of relays (`src/model/electrical/relays.rs`, docs/protection.md) names its settings as FMU
//! parameters: every name must be a Real parameter of the variable table that sets the very
//! field the row reads, so a row added with a wrong or missing parameter fails here.

use electric_ship::fmi::variables::{find_by_name, Data, Value};
use electric_ship::model::electrical::relays::{Pickup, Setting, SET_RELAYS};

#[test]
fn every_setting_of_the_relay_table_is_the_fmu_parameter_it_names() {
    for r in &SET_RELAYS {
        let mut settings: Vec<Setting> = vec![r.delay];
        if let Pickup::Param { name, get, .. } = r.pickup {
            settings.push((name, get));
        }
        for (name, get) in settings {
            let var = find_by_name(name).unwrap_or_else(|| panic!("{}: no variable {name}", r.name));
            assert!(var.is_settable(), "{name} is not settable");
            let mut d = Data::default();
            let v = get(&d.params.protection) * 0.5 + 0.25;
            assert!(var.set(&mut d, Value::Real(v)), "{name} refuses {v}");
            assert_eq!(get(&d.params.protection), v, "{name} does not set the field row '{}' reads", r.name);
        }
    }
}
