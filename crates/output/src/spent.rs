//! Spent stages in the vehicle's 3D scene: each its own entity (a marker, a label and its track
//! so far) in every `/rocket/scene` message from its separation on, so that the seek rule holds
//! for them too; their impacts in `/events`.

use dynamics::flight::{EventKind, Flight};
use nalgebra::{UnitQuaternion, Vector3};

use crate::OutputError;
use crate::event_list::EventRow;
use crate::finite::FiniteGuard;
use crate::foxglove::{self as fx, Entity, Rgba};
use crate::geo::SiteFrame;

/// A spent stage's flight, to draw beside the vehicle's.
#[derive(Debug, Clone, Copy)]
pub struct SpentTrack<'a> {
    /// Its label in the scene and the events ("stage 1").
    pub label: &'a str,
    /// Its flight from the separation to the impact, on the mission clock.
    pub flight: &'a Flight,
}

/// Most points of a spent stage's track in one message (decimated evenly beyond that).
const MAX_TRACK_POINTS: usize = 96;

/// Grey of the spent stages.
const SPENT_GREY: Rgba = Rgba(0.65, 0.65, 0.7, 1.0);

/// The spent stages of one record, as the scene draws them at a time.
pub(crate) struct SpentScene<'a> {
    tracks: Vec<Track<'a>>,
    /// Edge of a marker cube, m (scaled like the rocket model).
    marker_m: f64,
}

struct Track<'a> {
    label: &'a str,
    /// Positions in the site's ENU frame, m, with their times, s.
    points: Vec<(f64, Vector3<f64>)>,
    stride: usize,
}

impl<'a> SpentScene<'a> {
    /// The tracks of `spent` in the frame of `site` (positions of every sample and event in
    /// time order); `marker_m` is the edge of the markers.
    pub(crate) fn new(
        spent: &[SpentTrack<'a>],
        site: &SiteFrame,
        marker_m: f64,
    ) -> Result<Self, OutputError> {
        let mut tracks = Vec::with_capacity(spent.len());
        for s in spent {
            let items = crate::timeline(s.flight)?;
            let points: Vec<(f64, Vector3<f64>)> = (items.iter())
                .map(|i| (i.t_s(), site.r_enu_m(&i.sample().r_ecef_m)))
                .collect();
            let stride = points.len().div_ceil(MAX_TRACK_POINTS).max(1);
            tracks.push(Track {
                label: s.label,
                points,
                stride,
            });
        }
        Ok(Self { tracks, marker_m })
    }

    /// The entities at mission time `t_s`: each stage separated by then, at its latest
    /// position at or before `t_s` (where it lies once it has come down), with its track so far.
    pub(crate) fn entities(
        &self,
        g: &mut FiniteGuard,
        t_s: f64,
    ) -> Result<Vec<Entity>, OutputError> {
        let mut out = Vec::new();
        for (k, track) in self.tracks.iter().enumerate() {
            let n = track.points.partition_point(|p| p.0 <= t_s);
            if n == 0 {
                continue; // not separated yet
            }
            let here = track.points[n - 1].1;
            let mut path: Vec<Vector3<f64>> = (track.points[..n].iter().step_by(track.stride))
                .map(|p| p.1)
                .collect();
            if (n - 1) % track.stride != 0 {
                path.push(here);
            }
            let mut e = Entity::new(&format!("spent_stage_{}", k + 1), "map", false);
            let edge = Vector3::repeat(self.marker_m);
            e.cylinders.push(fx::cylinder(
                g,
                &here,
                &UnitQuaternion::identity(),
                &edge,
                1.0,
                1.0,
                SPENT_GREY,
            )?);
            if path.len() >= 2 {
                e.lines
                    .push(fx::line(g, fx::LINE_STRIP, &path, 1.5, SPENT_GREY)?);
            }
            e.texts.push(fx::text(
                g,
                &(here + Vector3::new(0.0, 0.0, 1.5 * self.marker_m)),
                track.label,
                12.0,
                SPENT_GREY,
            )?);
            out.push(e);
        }
        Ok(out)
    }
}

/// The events of the spent stages that `/events` carries (their impacts), in time order.
pub(crate) fn spent_events(spent: &[SpentTrack<'_>]) -> Vec<EventRow> {
    let mut out: Vec<EventRow> = (spent.iter())
        .flat_map(|s| {
            (s.flight.events.iter())
                .filter(|e| e.kind == EventKind::Impact)
                .map(move |e| {
                    let p = &e.sample;
                    EventRow {
                        t_s: p.t_s,
                        event: format!("{} impact", s.label),
                        detail: format!(
                            "{:.4} deg, {:.4} deg",
                            p.latitude_rad.to_degrees(),
                            p.longitude_rad.to_degrees()
                        ),
                    }
                })
        })
        .collect();
    out.sort_by(|a, b| a.t_s.total_cmp(&b.t_s));
    out
}
