use super::halton::{HaltonBall, halton_point};
use super::parallel_map::{parallel_map, worker_count};
use super::region::{Region, RegionError, RegionPoint};
use crate::model::Robot;
use crate::progress::Progress;
use crate::workspace::Workspace;

/// How densely the region is explored.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sampling {
    /// Instants of the pass (evenly spaced, both ends included).
    pub times: usize,
    /// Tube offsets per instant: half on the tube's surface, half inside.
    pub offsets_per_time: usize,
    /// Best samples of each figure that coordinate ascent starts from.
    pub climb_starts: usize,
    /// Times the ascent halves its step before it stops.
    pub climb_halvings: usize,
}

impl Default for Sampling {
    fn default() -> Self {
        Sampling {
            times: 128,
            offsets_per_time: 32,
            climb_starts: 3,
            climb_halvings: 7,
        }
    }
}

/// Moves tried at one step size before it is halved anyway.
const MOVES_PER_STEP: usize = 3;

/// What a set of region bounds is the extremes of, at one region point.
pub trait RegionFigures: Clone {
    /// How many figures there are (the same at every region point).
    fn count(&self) -> usize;
    /// Figure `k` (0-based) as a score to maximise.
    fn score(&self, k: usize) -> f64;
}

/// Evaluates the figures at a region point.
pub trait FigureSource {
    type Figures: RegionFigures;
    /// What the figures' maxima are, for the progress report (e.g. "bounds").
    const NAME: &'static str;
    fn evaluate(
        &mut self,
        robot: &Robot,
        ws: &mut Workspace,
        point: &RegionPoint,
    ) -> Result<Self::Figures, RegionError>;
}

/// Joints the task does not move (their columns of J vanish on the region, e.g. the
/// PUMA 560's wrist in the position task): the region also spans
/// |q_j - q_j(centre)| <= `radius` for each of them, since inverse kinematics never
/// moves them. Empty for most tasks.
#[derive(Clone, Debug, PartialEq)]
pub struct FreeJoints {
    pub joints: Vec<usize>,
    pub radius: f64,
}

impl FreeJoints {
    pub const NONE: FreeJoints = FreeJoints {
        joints: Vec::new(),
        radius: 0.0,
    };
}

/// A region point with the free joints' offsets and its figures.
#[derive(Clone, Debug)]
pub struct Sample<F> {
    pub point: RegionPoint,
    pub free_offset: Vec<f64>,
    pub figures: F,
}

/// The best sample of every figure and how many points were evaluated.
pub struct Explored<F> {
    pub best: Vec<Sample<F>>,
    pub evaluated: usize,
}

/// One thread's buffers for evaluating region points: every point is a function of its
/// (t, offset, free offset) and the seed it is followed from alone.
#[derive(Clone)]
struct Evaluator<'a, 'r, S> {
    robot: &'a Robot,
    region: Region<'r>,
    ws: Workspace,
    source: S,
    free: &'a FreeJoints,
    /// The free joints' positions at the centre (inverse kinematics keeps them).
    free_centre: Vec<f64>,
}

impl<S: FigureSource> Evaluator<'_, '_, S> {
    /// The region point h(q) = xd(t) + offset, followed from `seed`, with the free
    /// joints at their centre plus `free_offset`, and its figures.
    fn sample(
        &mut self,
        t: f64,
        offset: &[f64],
        free_offset: &[f64],
        seed: &RegionPoint,
    ) -> Result<Sample<S::Figures>, RegionError> {
        let mut point = self.region.point(self.robot, &mut self.ws, t, offset, seed)?;
        for ((&joint, centre), u) in self.free.joints.iter().zip(&self.free_centre).zip(free_offset) {
            point.q[joint] = centre + u;
        }
        self.evaluate(point, free_offset.to_vec())
    }

    fn evaluate(
        &mut self,
        point: RegionPoint,
        free_offset: Vec<f64>,
    ) -> Result<Sample<S::Figures>, RegionError> {
        let figures = self.source.evaluate(self.robot, &mut self.ws, &point)?;
        Ok(Sample {
            point,
            free_offset,
            figures,
        })
    }

    /// A centre of the region and its planned (offset, free offset) samples, in order.
    fn sample_about(
        &mut self,
        centre: &RegionPoint,
        planned: &[(Vec<f64>, Vec<f64>)],
    ) -> Result<Vec<Sample<S::Figures>>, RegionError> {
        let mut samples = Vec::with_capacity(1 + planned.len());
        samples.push(self.evaluate(centre.clone(), vec![0.0; self.free.joints.len()])?);
        for (offset, free_offset) in planned {
            samples.push(self.sample(centre.t, offset, free_offset, centre)?);
        }
        Ok(samples)
    }

    /// Coordinate ascent of figure `k` in (t, offset, free offset) from `start`: first
    /// improving move of +-dt, +-du or +-dw along one coordinate (the offset projected
    /// back into the tube, the free offset clamped into its box), steps halved when no
    /// move helps or after [`MOVES_PER_STEP`] moves. Returns every sample it tried, in order.
    fn climb(
        &mut self,
        k: usize,
        start: &Sample<S::Figures>,
        time_step: f64,
        halvings: usize,
    ) -> Result<Vec<Sample<S::Figures>>, RegionError> {
        let (t0, t1) = self.region.pass();
        let radius = self.region.radius;
        let free_radius = self.free.radius;
        let m = start.point.offset.len();
        let w = start.free_offset.len();
        let mut tried = Vec::new();
        let mut current = start.clone();
        let (mut dt, mut du, mut dw) = (time_step, radius / 2.0, free_radius / 2.0);
        for _ in 0..halvings {
            for _ in 0..MOVES_PER_STEP {
                let mut moved = false;
                'coordinates: for coordinate in 0..=m + w {
                    for sign in [1.0, -1.0] {
                        let mut t = current.point.t;
                        let mut offset = current.point.offset.clone();
                        let mut free_offset = current.free_offset.clone();
                        if coordinate == 0 {
                            t = (t + sign * dt).clamp(t0, t1);
                        } else if coordinate <= m {
                            offset[coordinate - 1] += sign * du;
                            project_into_ball(&mut offset, radius);
                        } else {
                            let u = &mut free_offset[coordinate - 1 - m];
                            *u = (*u + sign * dw).clamp(-free_radius, free_radius);
                        }
                        if t == current.point.t
                            && offset == current.point.offset
                            && free_offset == current.free_offset
                        {
                            continue;
                        }
                        let candidate = self.sample(t, &offset, &free_offset, &current.point)?;
                        let better = candidate.figures.score(k) > current.figures.score(k);
                        tried.push(candidate);
                        if better {
                            current = tried.last().expect("just pushed").clone();
                            moved = true;
                            break 'coordinates;
                        }
                    }
                }
                if !moved {
                    break;
                }
            }
            dt /= 2.0;
            du /= 2.0;
            dw /= 2.0;
        }
        Ok(tried)
    }
}

/// The best sample of every figure so far (the first of equals) and how many were seen.
struct Best<F> {
    best: Vec<Sample<F>>,
    evaluated: usize,
}

impl<F: RegionFigures> Best<F> {
    fn record(&mut self, sample: &Sample<F>) {
        self.evaluated += 1;
        if self.best.is_empty() {
            self.best = vec![sample.clone(); sample.figures.count()];
        }
        for (k, best) in self.best.iter_mut().enumerate() {
            if sample.figures.score(k) > best.figures.score(k) {
                *best = sample.clone();
            }
        }
    }

    /// Records the samples of each item in order.
    fn record_all(&mut self, items: Vec<Vec<Sample<F>>>) -> Vec<Sample<F>> {
        let all: Vec<Sample<F>> = items.into_iter().flatten().collect();
        all.iter().for_each(|sample| self.record(sample));
        all
    }
}

/// The largest value of every figure over a region (and the free joints' box).
///
/// Sampling is dense (the trajectory's instants, Halton offsets in the tube and in the
/// free joints' box), then each figure is maximised locally: coordinate ascent in the
/// (t, offset, free offset) parametrisation from its best samples at different
/// instants, so that every point tried is in the region. Each result is a figure of a
/// configuration in the region: the largest found, a local maximum, not a guaranteed
/// supremum. The instants' samples, and then the ascents, run on every core
/// ([`parallel_map`]) and are folded in the order one thread would take them, so the
/// result does not depend on the number of cores.
pub fn explore<S: FigureSource + Clone + Send>(
    robot: &Robot,
    region: Region,
    ws: Workspace,
    free: &FreeJoints,
    sampling: &Sampling,
    source: S,
    progress: &mut dyn Progress,
) -> Result<Explored<S::Figures>, RegionError>
where
    S::Figures: Send + Sync,
{
    let centres = region.centre.clone();
    let (t0, t1) = region.pass();
    let radius = region.radius;
    let m = centres[0].offset.len();
    let w = free.joints.len();
    let evaluator = Evaluator {
        robot,
        region,
        ws,
        source,
        free,
        free_centre: free.joints.iter().map(|&j| centres[0].q[j]).collect(),
    };
    let mut workers = vec![evaluator; worker_count()];
    let mut best = Best {
        best: Vec::new(),
        evaluated: 0,
    };

    let planned = planned_offsets(centres.len(), m, free, sampling, radius);
    let per_centre = 1 + sampling.offsets_per_time;
    progress.begin(
        &format!(
            "{}: sampling {} points, tube {radius:.6}",
            S::NAME,
            centres.len() * per_centre
        ),
        (centres.len() * per_centre) as u64,
    );
    let sampled = parallel_map(
        &mut workers,
        centres.len(),
        |worker, i| worker.sample_about(&centres[i], &planned[i]),
        |_| per_centre as u64,
        progress,
    )?;
    let samples = best.record_all(sampled);

    let time_step = if centres.len() > 1 {
        (t1 - t0) / (centres.len() - 1) as f64
    } else {
        0.0
    };
    let climbs: Vec<(usize, &Sample<S::Figures>)> = (0..best.best.len())
        .flat_map(|k| {
            starts(&samples, k, sampling.climb_starts)
                .into_iter()
                .map(move |s| (k, s))
        })
        .collect();
    let climb_budget = climbs.len() * sampling.climb_halvings * MOVES_PER_STEP * 2 * (m + w + 1);
    progress.begin(
        &format!("{}: local maxima from {} starts", S::NAME, climbs.len()),
        climb_budget as u64,
    );
    let climbed = parallel_map(
        &mut workers,
        climbs.len(),
        |worker, i| worker.climb(climbs[i].0, climbs[i].1, time_step, sampling.climb_halvings),
        |tried| tried.len() as u64,
        progress,
    )?;
    best.record_all(climbed);
    Ok(Explored {
        best: best.best,
        evaluated: best.evaluated,
    })
}

/// The (offset, free offset) of each instant's samples, in the Halton order: every other
/// offset on the tube's surface, where extremes often sit, and the free offsets on their
/// box's surface every other pair.
fn planned_offsets(
    instants: usize,
    m: usize,
    free: &FreeJoints,
    sampling: &Sampling,
    radius: f64,
) -> Vec<Vec<(Vec<f64>, Vec<f64>)>> {
    let w = free.joints.len();
    let mut ball = HaltonBall::new();
    let mut unit = vec![0.0; m];
    // The free offsets take the Halton coordinates after the tube's (other primes).
    let mut cube = vec![0.0; m + w];
    let mut free_offset = vec![0.0; w];
    let mut free_index = 0;
    (0..instants)
        .map(|_| {
            (0..sampling.offsets_per_time)
                .map(|k| {
                    ball.next_point(&mut unit);
                    let norm = unit.iter().map(|u| u * u).sum::<f64>().sqrt();
                    let scale = if k % 2 == 0 && norm > 0.0 {
                        radius / norm
                    } else {
                        radius
                    };
                    let offset: Vec<f64> = unit.iter().map(|u| u * scale).collect();
                    if w > 0 {
                        free_index += 1;
                        halton_point(free_index, &mut cube);
                        free_offset.copy_from_slice(&cube[m..]);
                        free_offset.iter_mut().for_each(|u| *u = 2.0 * *u - 1.0);
                        let largest = free_offset.iter().fold(0.0f64, |a, u| a.max(u.abs()));
                        let scale = if (k / 2) % 2 == 0 && largest > 0.0 {
                            free.radius / largest
                        } else {
                            free.radius
                        };
                        free_offset.iter_mut().for_each(|u| *u *= scale);
                    }
                    (offset, free_offset.clone())
                })
                .collect()
        })
        .collect()
}

/// The `count` best samples of figure `k` at different instants (distinct maxima are
/// more likely there than at two offsets of one instant).
fn starts<F: RegionFigures>(samples: &[Sample<F>], k: usize, count: usize) -> Vec<&Sample<F>> {
    let mut order: Vec<&Sample<F>> = samples.iter().collect();
    order.sort_by(|a, b| b.figures.score(k).total_cmp(&a.figures.score(k)));
    let mut chosen: Vec<&Sample<F>> = Vec::with_capacity(count);
    for sample in order {
        if chosen.len() == count {
            break;
        }
        if chosen.iter().all(|c| c.point.t != sample.point.t) {
            chosen.push(sample);
        }
    }
    chosen
}

fn project_into_ball(offset: &mut [f64], radius: f64) {
    let norm = offset.iter().map(|u| u * u).sum::<f64>().sqrt();
    if norm > radius {
        for u in offset.iter_mut() {
            *u *= radius / norm;
        }
    }
}
