//! Writes `ElectricShip_OspModelDescription.xml`, the OSP Interface Specification (OSP-IS,
//! version 1.0) file that OSP masters (libcosim) read beside the FMU to know its ports.
//!
//! The groups are listed here by variable name; every name is looked up in the variable table
//! ([`VARIABLES`]) and its unit taken from there, so the file cannot name a variable the FMU
//! does not have (the writer fails instead). `scripts/build-fmu` writes it to
//! `target/fmu/` with `cargo run --bin write-osp-description`; tests/python/test_osp.py
//! validates it against the OSP-IS schema and connects it to a second FMU in libcosim.
//!
//! What the groups mean (docs/model.md §13b). One file serves both modes, so every port obeys
//! the OSP-IS rules (a `LinearMechanicalPort` holds one `Force` and one `LinearVelocity`
//! group of opposite causalities; each group one causality) whatever `hull.external` is:
//! * per pod and tunnel thruster a `LinearMechanicalPort` (`pod1`, `pod2`, `bowThruster`,
//!   `sternThruster`): its delivered force out (N, body frame: a pod's `Fx`, `Fy`, a tunnel
//!   thruster's side force along y), the vessel's velocity in (`vessel.u`, `vessel.v`, m/s,
//!   body frame). In the external-hull mode it is a bond with the vessel model; in the closed
//!   ship the velocity inputs are not used and the force is what the FMU's own hull gets;
//! * the vessel as a whole, `LinearMechanicalPort` `vessel`: the actuators' total force
//!   `actuators.X`, `actuators.Y` out, the same velocity inputs in; a master connects the
//!   velocity either through `vessel` or through the thrusters' ports, each input once;
//! * observation only, `Generic` groups of outputs: the shafts (`pod1_shaft` …: motor torque
//!   and speed in per unit of the motor's ratings — the FMU integrates its shafts in both
//!   modes, so they are no bond), the points of attack, the yaw moment and the earth-frame
//!   force (`actuators_moment`), and the FMU's own hull or, in the external mode, its
//!   dead-reckoned track (`ship_motion`); `vessel_heading` holds the inputs `vessel.r`,
//!   `vessel.psi`;
//! * the bus: `BusFeedback` (power W, voltage pu, frequency Hz) and the external-grid group
//!   (`grid.U_pu`, `grid.f_pu` in; `grid.P`, `grid.Q`, `grid.G`, `grid.B` out);
//! * the set-points and commands: `Generic` groups; with thrust control the set-points in N
//!   (`thrust_setpoints`, inputs) and the thrust each drive can deliver now (`thrust_available`,
//!   outputs).

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use super::variables::find_by_name;
use super::xml::{empty, end, start, W};

/// The OSP-IS namespace of version 1.0.1 of the schema.
pub const NAMESPACE: &str = "https://open-simulation-platform.com/OspModelDescription/1.0.1";

/// A variable group: an OSP-IS element (`kind`) with its variables (name, axis) and nested
/// groups, in the order the schema's sequences require.
#[derive(Debug)]
pub struct Group {
    /// Element name in the schema (`Generic`, `Torque`, `AngularMechanicalPort`, ...).
    pub kind: &'static str,
    /// Group name (unique in the file).
    pub name: &'static str,
    /// Variables: FMU variable name and optional axis (`x`, `y`, `z`).
    pub vars: &'static [(&'static str, Option<&'static str>)],
    /// Nested groups.
    pub groups: &'static [Group],
}

const fn g(kind: &'static str, name: &'static str, vars: &'static [(&'static str, Option<&'static str>)]) -> Group {
    Group { kind, name, vars, groups: &[] }
}

/// The vessel's velocity, body frame, as every port's `LinearVelocity` group holds it.
const VELOCITY: &[(&str, Option<&str>)] = &[("vessel.u", Some("x")), ("vessel.v", Some("y"))];

/// A thruster's (or the vessel's) `LinearMechanicalPort`: its force out, the vessel's velocity in.
const fn port(name: &'static str, groups: &'static [Group]) -> Group {
    Group { kind: "LinearMechanicalPort", name, vars: &[], groups }
}

/// The top-level groups, in the order of the schema's `VariableGroupsType` sequence.
pub const GROUPS: &[Group] = &[
    g("Generic", "pod1_setpoints", &[("propulsion[1].alpha_set", None), ("propulsion[1].azimuth_set", None)]),
    g("Generic", "pod2_setpoints", &[("propulsion[2].alpha_set", None), ("propulsion[2].azimuth_set", None)]),
    g("Generic", "bowThruster_setpoints", &[("bowThruster.gamma_set", None), ("bowThruster.pitch_set", None)]),
    g("Generic", "sternThruster_setpoints", &[("sternThruster.gamma_set", None), ("sternThruster.pitch_set", None)]),
    g("Generic", "rudder_setpoint", &[("rudder.angle_set", None)]),
    // thrust control (plant.thrust_control, docs/model.md §12a): the set-points in N a thrust
    // allocation gives, and the thrust each drive can deliver now
    g(
        "Generic",
        "thrust_setpoints",
        &[
            ("propulsion[1].thrust_set", None),
            ("propulsion[2].thrust_set", None),
            ("bowThruster.thrust_set", None),
            ("sternThruster.thrust_set", None),
        ],
    ),
    g(
        "Generic",
        "thrust_available",
        &[
            ("propulsion[1].thrust_available", None),
            ("propulsion[2].thrust_available", None),
            ("bowThruster.thrust_available", None),
            ("sternThruster.thrust_available", None),
        ],
    ),
    g(
        "Generic",
        "plant_commands",
        &[
            ("plant.n_online", None),
            ("plant.hotel_scale", None),
            ("genset[1].trip_cmd", None),
            ("genset[2].trip_cmd", None),
            ("maneuver.start", None),
        ],
    ),
    Group {
        kind: "Generic",
        name: "external_grid",
        vars: &[("grid.Q", None), ("grid.G", None), ("grid.B", None)],
        groups: &[
            g("Voltage", "external_grid_voltage", &[("grid.U_pu", None)]),
            g("ElectricPower", "external_grid_power", &[("grid.P", None)]),
            g("Frequency", "external_grid_frequency", &[("grid.f_pu", None)]),
        ],
    },
    g("Generic", "vessel_heading", &[("vessel.r", None), ("vessel.psi", None)]),
    g(
        "Generic",
        "actuators_moment",
        &[("actuators.N", None), ("actuators.F_north", None), ("actuators.F_east", None)],
    ),
    g(
        "Generic",
        "ship_motion",
        &[("ship.u", None), ("ship.v", None), ("ship.r", None), ("ship.psi", None), ("ship.x", None), ("ship.y", None)],
    ),
    g("Generic", "pod1_attack", &[("propulsion[1].x_attack", None), ("propulsion[1].y_attack", None)]),
    g("Generic", "pod2_attack", &[("propulsion[2].x_attack", None), ("propulsion[2].y_attack", None)]),
    g("Generic", "bowThruster_attack", &[("bowThruster.x_attack", None)]),
    g("Generic", "sternThruster_attack", &[("sternThruster.x_attack", None)]),
    g("Generic", "pod1_shaft", &[("propulsion[1].M_pu", None), ("propulsion[1].omega_pu", None)]),
    g("Generic", "pod2_shaft", &[("propulsion[2].M_pu", None), ("propulsion[2].omega_pu", None)]),
    g("Generic", "bowThruster_shaft", &[("bowThruster.M_pu", None), ("bowThruster.omega_pu", None)]),
    g("Generic", "sternThruster_shaft", &[("sternThruster.M_pu", None), ("sternThruster.omega_pu", None)]),
    port("vessel", &[
        g("Force", "vessel_force", &[("actuators.X", Some("x")), ("actuators.Y", Some("y"))]),
        g("LinearVelocity", "vessel_velocity", VELOCITY),
    ]),
    port("pod1", &[
        g("Force", "pod1_force", &[("propulsion[1].Fx", Some("x")), ("propulsion[1].Fy", Some("y"))]),
        g("LinearVelocity", "pod1_velocity", VELOCITY),
    ]),
    port("pod2", &[
        g("Force", "pod2_force", &[("propulsion[2].Fx", Some("x")), ("propulsion[2].Fy", Some("y"))]),
        g("LinearVelocity", "pod2_velocity", VELOCITY),
    ]),
    port("bowThruster", &[
        g("Force", "bowThruster_force", &[("bowThruster.side_force", Some("y"))]),
        g("LinearVelocity", "bowThruster_velocity", VELOCITY),
    ]),
    port("sternThruster", &[
        g("Force", "sternThruster_force", &[("sternThruster.side_force", Some("y"))]),
        g("LinearVelocity", "sternThruster_velocity", VELOCITY),
    ]),
    Group {
        kind: "BusFeedback",
        name: "bus",
        vars: &[],
        groups: &[
            g("ElectricPower", "bus_power", &[("grid.P", None)]),
            g("Voltage", "bus_voltage", &[("bus.U_pu", None)]),
            g("Frequency", "bus_frequency", &[("bus.f", None)]),
        ],
    },
];

/// Error of the OSP writer: a group names a variable the table does not have, or XML failed.
#[derive(Debug)]
pub struct OspError(pub String);

impl std::fmt::Display for OspError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "OspModelDescription: {}", self.0)
    }
}

impl std::error::Error for OspError {}

impl From<std::io::Error> for OspError {
    fn from(e: std::io::Error) -> Self {
        OspError(e.to_string())
    }
}

fn write_group(w: &mut W, grp: &Group) -> Result<(), OspError> {
    start(w, grp.kind, &[("name", grp.name)])?;
    for (name, axis) in grp.vars {
        let var = find_by_name(name)
            .ok_or_else(|| OspError(format!("group '{}' names '{name}', which is not an FMU variable", grp.name)))?;
        let mut attrs: Vec<(&str, &str)> = vec![("ref", var.name)];
        if let Some(u) = var.unit {
            attrs.push(("unit", u));
        }
        if let Some(a) = axis {
            attrs.push(("axis", a));
        }
        empty(w, "Variable", &attrs)?;
    }
    for child in grp.groups {
        write_group(w, child)?;
    }
    end(w, grp.kind)?;
    Ok(())
}

/// The OSP-IS model description of the FMU (reproducible bytes).
pub fn osp_model_description() -> Result<String, OspError> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    start(&mut w, "OspModelDescription", &[("xmlns", NAMESPACE), ("version", "1.0")])?;
    start(&mut w, "VariableGroups", &[])?;
    for grp in GROUPS {
        write_group(&mut w, grp)?;
    }
    end(&mut w, "VariableGroups")?;
    end(&mut w, "OspModelDescription")?;
    let mut s = String::from_utf8(w.into_inner()).map_err(|e| OspError(e.to_string()))?;
    s.push('\n');
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(grp: &Group, out: &mut Vec<&'static str>) {
        out.push(grp.name);
        grp.groups.iter().for_each(|c| names(c, out));
    }

    #[test]
    fn every_group_name_is_unique_and_every_variable_exists() {
        let mut all = Vec::new();
        GROUPS.iter().for_each(|g| names(g, &mut all));
        let n = all.len();
        all.sort_unstable();
        all.dedup();
        assert_eq!(all.len(), n, "duplicate group names");
        let xml = osp_model_description().expect("all names are in the table");
        assert!(xml.contains(r#"<Variable ref="propulsion[1].M_pu" unit="1"/>"#));
        assert!(xml.contains(r#"<Variable ref="vessel.u" unit="m/s" axis="x"/>"#));
    }

    #[test]
    fn an_unknown_variable_is_an_error() {
        let bad = g("Generic", "bad", &[("no.such_variable", None)]);
        let mut w = Writer::new(Vec::new());
        let e = write_group(&mut w, &bad).expect_err("unknown name");
        assert!(e.0.contains("no.such_variable"), "{e}");
    }

    /// The causality of a group's own variables: one for all of them (the OSP-IS rule that
    /// a group has one causality throughout), `None` for a group without variables.
    fn causality(grp: &Group) -> Option<crate::fmi::variables::Causality> {
        let mut c = grp.vars.iter().map(|(n, _)| find_by_name(n).expect("in the table").causality);
        let first = c.next()?;
        assert!(c.all(|x| x == first), "group '{}' mixes causalities", grp.name);
        Some(first)
    }

    fn walk(grp: &Group, f: &mut dyn FnMut(&Group)) {
        f(grp);
        grp.groups.iter().for_each(|c| walk(c, f));
    }

    #[test]
    fn every_port_bonds_opposite_causalities_and_every_group_has_one() {
        use crate::fmi::variables::Causality::{Input, Output};
        let mut ports = 0;
        for top in GROUPS {
            walk(top, &mut |grp| {
                let _ = causality(grp);
                let pair = match grp.kind {
                    "LinearMechanicalPort" => ("Force", "LinearVelocity"),
                    "AngularMechanicalPort" => ("Torque", "AngularVelocity"),
                    _ => return,
                };
                ports += 1;
                let kinds: Vec<_> = grp.groups.iter().map(|g| g.kind).collect();
                assert_eq!(kinds, [pair.0, pair.1], "port '{}'", grp.name);
                let (a, b) = (causality(&grp.groups[0]), causality(&grp.groups[1]));
                assert!(matches!((a, b), (Some(Output), Some(Input)) | (Some(Input), Some(Output))), "port '{}': {a:?} / {b:?}", grp.name);
            });
        }
        assert_eq!(ports, 5, "vessel, two pods, two tunnel thrusters");
    }
}
