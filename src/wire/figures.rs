//! `GET /figures/{feasible-region,controllers,basin,capture}`: the data of the paper's Figs 4,
//! 3, 5 and 6 (JSON, or CSV), and their queries.

// utoipa's schema bounds take literals only.
#![allow(clippy::approx_constant)]

use std::fmt::Write as _;

use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::common::{Extras, gait_quantities};
use super::gait::GaitOut;
use super::table::cell;
use crate::gait::figures::{
    self, Basin, BasinEdge, CaptureCurve, Controllers, Coverage, FeasibleRegion, GaitPoint,
};
use crate::gait::{Reason, Strategy};

gait_quantities!(
    /// The query of Figs 4, 3 and 6: the nominal gait (named like a `gait` object, by exactly
    /// two quantities or `human_speed_mps` alone; default the paper's §5.1 human gait at
    /// 1.3 m/s, g = 10 m/s², ℓ = 1 m), the speed axis, the resolution.
    CurveQuery {
        /// Leg length ℓ in m for `human_speed_mps` (default 1, the paper's).
        #[serde(skip_serializing_if = "Option::is_none")]
        #[schema(minimum = 1e-12, maximum = 1e12)]
        pub leg_length_m: Option<f64>,
        /// Gravity g in m/s² for `human_speed_mps` (default 10, the paper's).
        #[serde(skip_serializing_if = "Option::is_none")]
        #[schema(minimum = 1e-12, maximum = 1e12)]
        pub gravity_mps2: Option<f64>,
        /// The smallest speed on the horizontal axis (default 0).
        #[serde(skip_serializing_if = "Option::is_none")]
        #[schema(minimum = 0.0, maximum = 1.0)]
        pub min_speed: Option<f64>,
        /// The largest speed on the horizontal axis (default 1).
        #[serde(skip_serializing_if = "Option::is_none")]
        #[schema(minimum = 0.0, maximum = 1.0)]
        pub max_speed: Option<f64>,
        /// Samples along the axis, both ends included (default 201).
        #[serde(skip_serializing_if = "Option::is_none")]
        #[schema(minimum = 2, maximum = 10001)]
        pub resolution: Option<usize>,
        /// Fig 3 only: the controllers with a step of this height (per ℓ) ahead of every step,
        /// around the level nominal gait; its drawing shows level ground beside it.
        #[serde(skip_serializing_if = "Option::is_none")]
        #[schema(exclusive_minimum = -2.0, exclusive_maximum = 2.0, example = 0.075)]
        pub step_height: Option<f64>,
    }
);

gait_quantities!(
    /// The query of Fig 5: the nominal gait (as for the other figures), the two speed axes,
    /// the resolution and the grid.
    BasinQuery {
        /// Leg length ℓ in m for `human_speed_mps` (default 1, the paper's).
        #[serde(skip_serializing_if = "Option::is_none")]
        #[schema(minimum = 1e-12, maximum = 1e12)]
        pub leg_length_m: Option<f64>,
        /// Gravity g in m/s² for `human_speed_mps` (default 10, the paper's).
        #[serde(skip_serializing_if = "Option::is_none")]
        #[schema(minimum = 1e-12, maximum = 1e12)]
        pub gravity_mps2: Option<f64>,
        /// The smallest wᵢ on the horizontal axis (default 0).
        #[serde(skip_serializing_if = "Option::is_none")]
        #[schema(minimum = 0.0, maximum = 1.0)]
        pub min_from_speed: Option<f64>,
        /// The largest wᵢ on the horizontal axis (default 1).
        #[serde(skip_serializing_if = "Option::is_none")]
        #[schema(minimum = 0.0, maximum = 1.0)]
        pub max_from_speed: Option<f64>,
        /// The smallest wᵢ₊₁ on the vertical axis (default 0).
        #[serde(skip_serializing_if = "Option::is_none")]
        #[schema(minimum = 0.0, maximum = 1.0)]
        pub min_to_speed: Option<f64>,
        /// The largest wᵢ₊₁ on the vertical axis (default 1).
        #[serde(skip_serializing_if = "Option::is_none")]
        #[schema(minimum = 0.0, maximum = 1.0)]
        pub max_to_speed: Option<f64>,
        /// Samples along the right edge, and with `grid` per grid axis (default 201; at most
        /// 10001, or 1000 with a grid).
        #[serde(skip_serializing_if = "Option::is_none")]
        #[schema(minimum = 2, maximum = 10001)]
        pub resolution: Option<usize>,
        /// Also compute the reachable/unreachable grid, `resolution` × `resolution` cells over
        /// the axes (JSON and CSV only; default false).
        #[serde(skip_serializing_if = "Option::is_none")]
        pub grid: Option<bool>,
    }
);

/// A point of Fig 4's boundary.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct GaitPointOut {
    /// w₀.
    pub midstance_speed: f64,
    /// θ₀ = arccos((w₀² + 2)/3), rad.
    pub half_angle: f64,
}

/// Fig 4: the feasible steady gaits `0 < θ₀ < arccos((w₀² + 2)/3)`, `0 < w₀ < 1` (the
/// corrected Eqn 14), and the nominal gait in it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct FeasibleRegionOut {
    /// The gait marked (the paper's: human walking, §5.1).
    pub nominal: GaitOut,
    /// The w₀ axis, from.
    pub min_speed: f64,
    /// The w₀ axis, to.
    pub max_speed: f64,
    /// The boundary θ₀(w₀) at each sampled w₀; the feasible gaits lie below it.
    pub boundary: Vec<GaitPointOut>,
    /// On a slope: γ, rad.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub slope: Option<f64>,
    /// On a slope: the lower boundary at each sampled w₀ (the shortest steady step: downhill a
    /// short step brakes, uphill it cannot push hard enough); the feasible gaits lie between.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lower: Option<Vec<GaitPointOut>>,
}

impl From<&FeasibleRegion> for FeasibleRegionOut {
    fn from(f: &FeasibleRegion) -> Self {
        let on_slope = f.slope != 0.0;
        let points = |ps: &[GaitPoint]| {
            ps.iter()
                .map(|p| GaitPointOut {
                    midstance_speed: p.midstance_speed,
                    half_angle: p.half_angle,
                })
                .collect()
        };
        FeasibleRegionOut {
            nominal: GaitOut::new(
                &f.nominal,
                Extras {
                    units: None,
                    terrain: on_slope,
                },
            ),
            min_speed: f.speeds.min(),
            max_speed: f.speeds.max(),
            boundary: points(&f.boundary),
            slope: on_slope.then_some(f.slope),
            lower: on_slope.then(|| points(&f.lower)),
        }
    }
}

impl FeasibleRegionOut {
    /// `midstance_speed,half_angle`, a row a sample.
    #[must_use]
    pub fn csv(&self) -> String {
        let mut out = String::from("midstance_speed,half_angle\n");
        for p in &self.boundary {
            let _ = writeln!(out, "{},{}", p.midstance_speed, p.half_angle);
        }
        out
    }
}

/// A range of measured speeds.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct SpeedIntervalOut {
    /// From.
    pub min_speed: f64,
    /// To.
    pub max_speed: f64,
}

/// A speed where a controller starts or stops answering.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct EdgeOut {
    /// wᵢ at the edge.
    pub speed: f64,
    /// What `POST /control` answers just beyond it, on the side without an answer.
    pub reason: Reason,
    /// The controller's output at the edge, a hair (1e-10 relative) inside the side with an
    /// answer: P for push-off control, θ for step-length control (for the switching controller,
    /// that of the controller it uses there).
    pub value: Option<f64>,
}

/// Where a controller answers on the axis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct CoverageOut {
    /// The speeds where it answers (`POST /control` gives a step).
    pub answers: Vec<SpeedIntervalOut>,
    /// The speeds where it has none (`POST /control` answers 422).
    pub no_answer: Vec<SpeedIntervalOut>,
    /// The edges between the two, computed from the model (bracketed roots).
    pub edges: Vec<EdgeOut>,
}

impl From<&Coverage> for CoverageOut {
    fn from(c: &Coverage) -> Self {
        let interval = |i: &figures::SpeedInterval| SpeedIntervalOut {
            min_speed: i.min_speed,
            max_speed: i.max_speed,
        };
        CoverageOut {
            answers: c.answers.iter().map(interval).collect(),
            no_answer: c.no_answer.iter().map(interval).collect(),
            edges: c
                .edges
                .iter()
                .map(|e| EdgeOut {
                    speed: e.speed,
                    reason: e.reason,
                    value: e.value,
                })
                .collect(),
        }
    }
}

/// One measured speed of Fig 3.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct ControllerSampleOut {
    /// wᵢ.
    pub measured_speed: f64,
    /// Push-off control's P (θ = θ₀); null where it has no answer.
    pub push_off: Option<f64>,
    /// Step-length control's θ (P = P₀), rad; null where it has no answer.
    pub half_angle: Option<f64>,
    /// The controller the switching controller uses; null where it has no answer.
    pub switching: Option<Strategy>,
}

/// Fig 3: push-off control's P and step-length control's θ against the measured speed wᵢ,
/// and where each controller, and the switching controller, answers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct ControllersOut {
    /// The gait controlled around.
    pub nominal: GaitOut,
    /// w* = w₀, the speed every step aims at.
    pub target_speed: f64,
    /// The wᵢ axis, from.
    pub min_speed: f64,
    /// The wᵢ axis, to.
    pub max_speed: f64,
    /// Each sampled wᵢ.
    pub samples: Vec<ControllerSampleOut>,
    /// Push-off control (§5.3.1).
    pub push_off_control: CoverageOut,
    /// Step-length control (§5.3.2).
    pub step_length_control: CoverageOut,
    /// The switching controller (§5.3.3): push-off control below w₀, step-length at or above.
    pub switching: CoverageOut,
    /// On a slope: γ, rad (every step on it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub slope: Option<f64>,
    /// With a step ahead: its height, per ℓ (every step onto it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step_height: Option<f64>,
}

impl From<&Controllers> for ControllersOut {
    fn from(c: &Controllers) -> Self {
        let (level, slope) = (c.ground.is_level(), c.ground.slope_angle());
        ControllersOut {
            nominal: GaitOut::new(
                &c.nominal,
                Extras {
                    units: None,
                    terrain: c.nominal.slope != 0.0,
                },
            ),
            target_speed: c.target_speed,
            min_speed: c.speeds.min(),
            max_speed: c.speeds.max(),
            samples: c
                .samples
                .iter()
                .map(|s| ControllerSampleOut {
                    measured_speed: s.measured_speed,
                    push_off: s.push_off,
                    half_angle: s.half_angle,
                    switching: s.switching,
                })
                .collect(),
            push_off_control: (&c.push_off).into(),
            step_length_control: (&c.step_length).into(),
            switching: (&c.switching).into(),
            slope: slope.filter(|_| !level),
            step_height: c.ground.step_height().filter(|_| !level),
        }
    }
}

impl ControllersOut {
    /// `measured_speed,push_off,half_angle,switching`, a row a sample, empty cells where a
    /// controller has no answer.
    #[must_use]
    pub fn csv(&self) -> String {
        let mut out = String::from("measured_speed,push_off,half_angle,switching\n");
        for s in &self.samples {
            let _ = writeln!(
                out,
                "{},{},{},{}",
                s.measured_speed,
                cell(s.push_off),
                cell(s.half_angle),
                s.switching.map_or("", Strategy::code)
            );
        }
        out
    }
}

/// A point (wᵢ, wᵢ₊₁) of Fig 5.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct SpeedPairOut {
    /// wᵢ.
    pub from_speed: f64,
    /// wᵢ₊₁.
    pub to_speed: f64,
}

/// One edge of the basin, as a polyline.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct BasinEdgeOut {
    /// Which edge.
    pub edge: BasinEdge,
    /// Its points, in counter-clockwise order around the basin.
    pub points: Vec<SpeedPairOut>,
}

/// The reachable and unreachable cells of the basin.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct BasinGridOut {
    /// wᵢ of each column.
    pub from_speeds: Vec<f64>,
    /// wᵢ₊₁ of each row.
    pub to_speeds: Vec<f64>,
    /// `reachable[j][i]`: whether one step takes `from_speeds[i]` to `to_speeds[j]`, as
    /// `POST /reachability` would say.
    pub reachable: Vec<Vec<bool>>,
}

/// Fig 5: the one-step basin of attraction in the (wᵢ, wᵢ₊₁) plane, bounded by its four
/// edges (the right one in closed form); with `grid=true` also a grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct BasinOut {
    /// The gait marked on the diagonal of steady gaits.
    pub nominal: GaitOut,
    /// The wᵢ axis, from.
    pub min_from_speed: f64,
    /// The wᵢ axis, to.
    pub max_from_speed: f64,
    /// The wᵢ₊₁ axis, from.
    pub min_to_speed: f64,
    /// The wᵢ₊₁ axis, to.
    pub max_to_speed: f64,
    /// Where the right edge meets wᵢ₊₁ = 0: the capture edge of Fig 6.
    pub capture_speed: f64,
    /// The four edges, counter-clockwise: together a closed boundary of the basin.
    pub edges: Vec<BasinEdgeOut>,
    /// The grid, when asked for with `grid=true`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub grid: Option<BasinGridOut>,
}

impl From<&Basin> for BasinOut {
    fn from(b: &Basin) -> Self {
        BasinOut {
            nominal: GaitOut::new(&b.nominal, Extras::default()),
            min_from_speed: b.from_speeds.min(),
            max_from_speed: b.from_speeds.max(),
            min_to_speed: b.to_speeds.min(),
            max_to_speed: b.to_speeds.max(),
            capture_speed: b.capture_speed,
            edges: b
                .edges
                .iter()
                .map(|(edge, points)| BasinEdgeOut {
                    edge: *edge,
                    points: points
                        .iter()
                        .map(|p| SpeedPairOut {
                            from_speed: p.from_speed,
                            to_speed: p.to_speed,
                        })
                        .collect(),
                })
                .collect(),
            grid: b.grid.as_ref().map(|g| BasinGridOut {
                from_speeds: g.from_speeds.clone(),
                to_speeds: g.to_speeds.clone(),
                reachable: g.reachable.clone(),
            }),
        }
    }
}

impl BasinOut {
    /// `edge,from_speed,to_speed` for the edges, or with the grid
    /// `from_speed,to_speed,reachable`, a row a cell.
    #[must_use]
    pub fn csv(&self) -> String {
        if let Some(g) = &self.grid {
            let mut out = String::with_capacity(48 * g.to_speeds.len() * g.from_speeds.len() + 32);
            out.push_str("from_speed,to_speed,reachable\n");
            for (wt, row) in g.to_speeds.iter().zip(&g.reachable) {
                for (wi, reachable) in g.from_speeds.iter().zip(row) {
                    let _ = writeln!(out, "{wi},{wt},{reachable}");
                }
            }
            return out;
        }
        let mut out = String::from("edge,from_speed,to_speed\n");
        for e in &self.edges {
            for p in &e.points {
                let _ = writeln!(out, "{},{},{}", e.edge.code(), p.from_speed, p.to_speed);
            }
        }
        out
    }
}

/// One sampled speed of Fig 6.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct CaptureSampleOut {
    /// wᵢ.
    pub measured_speed: f64,
    /// θ of the capture step, rad; null where none exists.
    pub half_angle: Option<f64>,
    /// D = 2 sin θ; null where none exists.
    pub step_length: Option<f64>,
}

/// Where the capture step stops existing.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct CaptureEdgeOut {
    /// wᵢ at the edge: above it `POST /capture` answers 422 (`takeoff_before_heel_strike`).
    pub measured_speed: f64,
    /// θ of the capture step there, on the take-off bound of Eqn 3, rad.
    pub half_angle: f64,
    /// D = 2 sin θ there.
    pub step_length: f64,
}

/// Fig 6: the one-step capture step length against the mid-stance speed, and its edge.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct CaptureFigureOut {
    /// The paper's nominal gait, for reference.
    pub nominal: GaitOut,
    /// The wᵢ axis, from.
    pub min_speed: f64,
    /// The wᵢ axis, to.
    pub max_speed: f64,
    /// Each sampled wᵢ, as `POST /capture` answers it.
    pub samples: Vec<CaptureSampleOut>,
    /// The speed where the capture step stops existing (closed form).
    pub edge: CaptureEdgeOut,
}

impl From<&CaptureCurve> for CaptureFigureOut {
    fn from(c: &CaptureCurve) -> Self {
        CaptureFigureOut {
            nominal: GaitOut::new(&c.nominal, Extras::default()),
            min_speed: c.speeds.min(),
            max_speed: c.speeds.max(),
            samples: c
                .samples
                .iter()
                .map(|s| CaptureSampleOut {
                    measured_speed: s.measured_speed,
                    half_angle: s.capture.map(|k| k.half_angle),
                    step_length: s.capture.map(|k| k.step_length),
                })
                .collect(),
            edge: CaptureEdgeOut {
                measured_speed: c.edge_speed,
                half_angle: c.edge_half_angle,
                step_length: c.edge_step_length,
            },
        }
    }
}

impl CaptureFigureOut {
    /// `measured_speed,half_angle,step_length`, a row a sample, empty cells past the edge.
    #[must_use]
    pub fn csv(&self) -> String {
        let mut out = String::from("measured_speed,half_angle,step_length\n");
        for s in &self.samples {
            let _ = writeln!(
                out,
                "{},{},{}",
                s.measured_speed,
                cell(s.half_angle),
                cell(s.step_length)
            );
        }
        out
    }
}
