//! Model and solver parameters (MODEL.md §Parameters), set in a file with `set KEY = NUMBER`.

use serde::Serialize;

/// Every parameter of the model and the relaxation, after defaults and `set`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Params {
    pub wale_pitch: f64,
    pub course_height: f64,
    pub bed_gap: f64,
    pub yarn_radius: f64,
    pub k_yarn: f64,
    pub k_wale: f64,
    pub k_shear: f64,
    /// In-plane bending stiffness of the hinges, in units of k_yarn·p² (MODEL.md §3); 0: no
    /// hinges, the paper's model.
    pub k_bend: f64,
    /// Every mass keeps the z of its layer and moves in x, y only (MODEL.md §4); written as
    /// `set planar = 1` or `0`, exported as that number.
    #[serde(serialize_with = "as_zero_or_one")]
    pub planar: bool,
    pub mass: f64,
    pub damping: f64,
    pub dt: f64,
    pub tolerance: f64,
    pub max_steps: u64,
}

impl Default for Params {
    fn default() -> Params {
        Params {
            wale_pitch: 1.0,
            course_height: 0.8,
            bed_gap: 0.5,
            yarn_radius: 0.1,
            k_yarn: 1.0,
            k_wale: 1.0,
            k_shear: 0.25,
            k_bend: 0.2,
            planar: true,
            mass: 1.0,
            damping: 0.1,
            dt: 0.0,
            tolerance: 1e-6,
            max_steps: 200_000,
        }
    }
}

/// Largest `max_steps` accepted: beyond this a run would not end in a working day.
pub const MAX_STEPS_LIMIT: u64 = 1_000_000_000_000;

/// The keys `set` accepts, in MODEL.md's order.
pub const KEYS: &[&str] = &[
    "wale_pitch",
    "course_height",
    "bed_gap",
    "yarn_radius",
    "k_yarn",
    "k_wale",
    "k_shear",
    "k_bend",
    "planar",
    "mass",
    "damping",
    "dt",
    "tolerance",
    "max_steps",
];

fn as_zero_or_one<S: serde::Serializer>(planar: &bool, serializer: S) -> Result<S::Ok, S::Error> {
    serializer.serialize_u8(u8::from(*planar))
}

/// Why a `set` was refused, or accepted with a caveat.
#[derive(Clone, Debug, PartialEq)]
pub enum SetOutcome {
    Accepted,
    /// Accepted, but worth a warning.
    Warning(String),
    UnknownKey,
    /// Refused, with the reason.
    Invalid(String),
}

impl Params {
    /// Version 1 of the model contract: no hinges, masses free in 3D (MODEL.md: `set k_bend =
    /// 0` with `set planar = 0`).
    pub fn is_version_1(&self) -> bool {
        self.k_bend == 0.0 && !self.planar
    }

    /// Applies `set key = value`, checking the value's range.
    pub fn set(&mut self, key: &str, value: f64) -> SetOutcome {
        if !KEYS.contains(&key) {
            return SetOutcome::UnknownKey;
        }
        if !value.is_finite() {
            return SetOutcome::Invalid(format!("`{key}` must be finite"));
        }
        match key {
            "max_steps" => {
                if value < 1.0 || value.fract() != 0.0 {
                    return SetOutcome::Invalid(format!(
                        "`max_steps` must be a whole number of at least 1, found {value}"
                    ));
                }
                if value > MAX_STEPS_LIMIT as f64 {
                    return SetOutcome::Invalid(format!(
                        "`max_steps` is {value}, the limit is {MAX_STEPS_LIMIT}"
                    ));
                }
                self.max_steps = value as u64;
                return SetOutcome::Accepted;
            }
            "planar" => {
                if value != 0.0 && value != 1.0 {
                    return SetOutcome::Invalid(format!(
                        "`planar` must be 1 (masses move in their layer's plane) or 0 (in 3D), found {value}"
                    ));
                }
                self.planar = value == 1.0;
                return SetOutcome::Accepted;
            }
            "k_bend" if value < 0.0 => {
                return SetOutcome::Invalid(format!(
                    "`k_bend` must be positive, or 0 for no bending hinges, found {value}"
                ));
            }
            "dt" if value < 0.0 => {
                return SetOutcome::Invalid(format!(
                    "`dt` must be positive, or 0 to choose it automatically, found {value}"
                ));
            }
            "damping" if value < 0.0 => {
                return SetOutcome::Invalid(format!(
                    "`damping` must be positive (or 0), found {value}"
                ));
            }
            "dt" | "damping" | "k_bend" => {}
            _ if value <= 0.0 => {
                return SetOutcome::Invalid(format!("`{key}` must be positive, found {value}"));
            }
            _ => {}
        }
        let slot = match key {
            "wale_pitch" => &mut self.wale_pitch,
            "course_height" => &mut self.course_height,
            "bed_gap" => &mut self.bed_gap,
            "yarn_radius" => &mut self.yarn_radius,
            "k_yarn" => &mut self.k_yarn,
            "k_wale" => &mut self.k_wale,
            "k_shear" => &mut self.k_shear,
            "k_bend" => &mut self.k_bend,
            "mass" => &mut self.mass,
            "damping" => &mut self.damping,
            "dt" => &mut self.dt,
            _ => &mut self.tolerance,
        };
        *slot = value;
        if key == "damping" && value == 0.0 {
            return SetOutcome::Warning(
                "`damping` is 0: undamped Verlet oscillates and may never meet the tolerance"
                    .to_owned(),
            );
        }
        SetOutcome::Accepted
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_follow_model_md() {
        let mut p = Params::default();
        assert_eq!(p.set("course_height", 0.9), SetOutcome::Accepted);
        assert_eq!(p.course_height, 0.9);
        assert!(matches!(
            p.set("course_height", 0.0),
            SetOutcome::Invalid(_)
        ));
        assert!(matches!(p.set("k_yarn", -1.0), SetOutcome::Invalid(_)));
        assert_eq!(p.set("dt", 0.0), SetOutcome::Accepted);
        assert!(matches!(p.set("dt", -1.0), SetOutcome::Invalid(_)));
        assert!(matches!(p.set("damping", 0.0), SetOutcome::Warning(_)));
        assert!(matches!(p.set("max_steps", 1.5), SetOutcome::Invalid(_)));
        assert_eq!(p.set("max_steps", 10.0), SetOutcome::Accepted);
        assert_eq!(p.max_steps, 10);
        assert_eq!(p.set("stitch", 1.0), SetOutcome::UnknownKey);
        assert_eq!(p.set("k_bend", 0.0), SetOutcome::Accepted);
        assert!(matches!(p.set("k_bend", -0.1), SetOutcome::Invalid(_)));
        assert_eq!(p.set("planar", 0.0), SetOutcome::Accepted);
        assert!(!p.planar);
        assert!(matches!(p.set("planar", 0.5), SetOutcome::Invalid(_)));
        assert!(matches!(p.set("planar", 2.0), SetOutcome::Invalid(_)));
        assert!(matches!(
            p.set("mass", f64::INFINITY),
            SetOutcome::Invalid(_)
        ));
    }
}
