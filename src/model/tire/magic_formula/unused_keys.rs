//! Notes naming the sections and the non-neutral keys of a `.tir` file that the model does not use, grouped
//! by reason.

use super::coefficients::MfVersion;
use crate::model::tire::tir::{TirFile, TirValue};

/// Reason a key is not used, for the notes (None = generic).
fn unused_reason(key: &str) -> Option<&'static str> {
    let k = key;
    if ["QTZ1", "MBELT", "LGYR"].contains(&k) {
        return Some("the gyroscopic couple is not modelled");
    }
    if ["PTX4", "PTY3", "DAMP_VLOW"].contains(&k) {
        return Some("MF low-speed damping is not modelled (wheelload's contact model has its own)");
    }
    if k == "LMUV" {
        return Some("speed-dependent friction (LMUV) is not modelled");
    }
    if ["LIP", "LMP"].contains(&k) {
        return Some("pressure/parking scaling factors are not modelled");
    }
    if [
        "Q_V2",
        "Q_FCX",
        "Q_FCY",
        "QFZ3",
        "Q_FZ3",
        "Q_FCY2",
        "Q_CAM",
        "Q_CAM1",
        "Q_CAM2",
        "Q_CAM3",
        "Q_FYS1",
        "Q_FYS2",
        "Q_FYS3",
        "DYNAMIC_STIFFNESS",
        "DYNAMIC_DAMPING",
        "MC_CONTOUR_A",
        "MC_CONTOUR_B",
    ]
    .contains(&k)
    {
        return Some("speed, Fx/Fy, camber and dynamic effects on the vertical stiffness are not modelled");
    }
    if ["BOTTOM_OFFST", "BOTTOM_STIFF", "BOTTOMING_RADIUS"].contains(&k) {
        return Some("rim bottoming is not modelled");
    }
    if ["Q_A1", "Q_A2"].contains(&k) {
        return Some("the contact patch length is not modelled");
    }
    if k == "QBZ6" {
        return Some("QBZ6 (book form of Bt) is not used: wheelload uses the QBZ4/QBZ5 form");
    }
    None
}

/// Notes about sections and keys of the file that the model does not use.
pub(super) fn unused_notes(f: &TirFile, used: &std::collections::HashSet<String>, version: MfVersion) -> Vec<String> {
    use std::collections::BTreeMap;
    let vname = match version {
        MfVersion::Mf52 => "MF 5.2",
        MfVersion::Mf61 => "MF 6.1",
    };
    let mut notes = Vec::new();
    let whole_section = |name: &str| -> Option<String> {
        Some(match name {
            "SHAPE" => "[SHAPE] is not used: the contact is a single point, the cross-section shape of 3D enveloping contact is not modelled".into(),
            "BOTTOMING_CURVE" => "[BOTTOMING_CURVE] is not supported: rim bottoming is not modelled".into(),
            "INERTIA" => "[INERTIA] is not used by the tyre force model: wheel/tyre mass and inertia belong to the vehicle's wheel".into(),
            "CONTACT_PATCH" => "[CONTACT_PATCH] is not supported: contact patch size, enveloping (effective road) and MF-Swift are not modelled".into(),
            "TURNSLIP_COEFFICIENTS" => "[TURNSLIP_COEFFICIENTS] is not supported: turn slip is not modelled (all zeta = 1)".into(),
            _ => return None,
        })
    };
    let harmless_section = |name: &str| {
        matches!(
            name,
            "MDI_HEADER"
                | "UNITS"
                | "VERTICAL_FORCE_RANGE"
                | "LONG_SLIP_RANGE"
                | "SLIP_ANGLE_RANGE"
                | "INCLINATION_ANGLE_RANGE"
                | "PRESSURE_RANGE"
                | "DEFLECTION_LOAD_CURVE"
        )
    };
    let known_sections = [
        "MODEL",
        "DIMENSION",
        "OPERATING_CONDITIONS",
        "TIRE_CONDITIONS",
        "VERTICAL",
        "STRUCTURAL",
        "SCALING_COEFFICIENTS",
        "LONGITUDINAL_COEFFICIENTS",
        "OVERTURNING_COEFFICIENTS",
        "LATERAL_COEFFICIENTS",
        "ROLLING_COEFFICIENTS",
        "ALIGNING_COEFFICIENTS",
    ];
    let harmless_keys = [
        "MESSAGES",
        "FUNCTION_NAME",
        "N_TIRE_STATES",
        "USER_SUB_ID",
        "HMAX_LOCAL",
        "SWITCH_INTEG",
        "TIME_SWITCH_INTEG",
        "ROAD_INCREMENT",
        "ROAD_DIRECTION",
        "FILE_TYPE",
        "FILE_VERSION",
        "FILE_FORMAT",
        "TIRE_VERSION",
    ];
    let mut seen = std::collections::HashSet::new();
    // (reason) -> list of "KEY = v" per section
    let mut groups: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for s in f.sections() {
        if !seen.insert(s.name.clone()) {
            continue;
        }
        if let Some(n) = whole_section(&s.name) {
            let nonzero = s.entries.values().any(|e| !matches!(e.value, TirValue::Number(x) if x == 0.0)) || !s.tables.is_empty();
            if nonzero || s.name == "SHAPE" || s.name == "BOTTOMING_CURVE" {
                notes.push(n);
            }
            continue;
        }
        if harmless_section(&s.name) {
            continue;
        }
        if !known_sections.contains(&s.name.as_str()) {
            if !s.entries.is_empty() || !s.tables.is_empty() {
                notes.push(format!("[{}] (line {}) is not a section wheelload uses: ignored", s.name, s.line));
            }
            continue;
        }
        for t in &s.tables {
            notes.push(format!("[{}] contains a numeric block at line {} ({} rows): ignored", s.name, t.line, t.rows.len()));
        }
        for (k, e) in &s.entries {
            if used.contains(k) || harmless_keys.contains(&k.as_str()) {
                continue;
            }
            let (neutral, shown) = match &e.value {
                TirValue::Number(x) => {
                    let neutral = if s.name == "SCALING_COEFFICIENTS" && k != "LMUV" { *x == 1.0 } else { *x == 0.0 };
                    (neutral, format!("{k} = {x}"))
                }
                TirValue::Text(t) => {
                    let u = t.to_ascii_uppercase();
                    let neutral = match k.as_str() {
                        "CONTACT_MODEL" => matches!(u.as_str(), "DEFAULT" | "POINT_FOLLOWER" | "SINGLE_POINT" | ""),
                        "BELT_DYNAMICS" => matches!(u.as_str(), "NO" | "OFF" | ""),
                        _ => false,
                    };
                    (neutral, format!("{k} = '{t}'"))
                }
            };
            if neutral {
                continue;
            }
            let reason = match k.as_str() {
                "CONTACT_MODEL" => "wheelload uses a single-point contact".to_string(),
                "BELT_DYNAMICS" => "belt (rigid ring) dynamics are not modelled".to_string(),
                "FE_METHOD" => "Chrono's friction-ellipse switch: wheelload always uses the MF combined-slip functions".to_string(),
                _ => match unused_reason(k) {
                    Some(r) => r.to_string(),
                    None if s.name == "STRUCTURAL" => "MF-Swift / rigid-ring structural dynamics are not modelled".to_string(),
                    None => format!("not part of the {vname} equations evaluated by wheelload"),
                },
            };
            groups.entry(reason).or_default().push(format!("[{}] {shown}", s.name));
        }
    }
    for (reason, keys) in groups {
        notes.push(format!("{}: {reason}", keys.join(", ")));
    }
    notes
}
