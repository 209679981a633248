//! An FMI 3.0 Co-Simulation instance behind the master's element-wise calls: a get or
//! set of some elements becomes one fmi3GetFloat64 / fmi3SetFloat64 over the whole
//! arrays that hold them. A set writes whole arrays, so the elements the master does not
//! set keep the values last set (their start values at first), mirrored here. Nothing
//! is allocated per call: the buffers are sized for every array at once.

use super::model_fmi3::{Flat, Layout};
use fmi::fmi3::instance::InstanceCS;
use fmi::fmi3::{CoSimulation, Common, Fmi3Error, Fmi3Res, GetSet};

/// Why a call failed: the FMU's status, or its request to end the simulation.
pub enum Fmi3Failure {
    Status(Fmi3Error),
    Terminate,
}

/// The arrays one call touches, gathered into buffers built once.
struct Gathered {
    vrs: Vec<u32>,
    /// Per array of the type, its offset in `values` when gathered (usize::MAX: not).
    offset: Vec<usize>,
    arrays: Vec<usize>,
    values: Vec<f64>,
}

impl Gathered {
    fn new(flat: &Flat<f64>) -> Gathered {
        Gathered {
            vrs: Vec::with_capacity(flat.arrays.len()),
            offset: vec![usize::MAX; flat.arrays.len()],
            arrays: Vec::with_capacity(flat.arrays.len()),
            values: vec![0.0; flat.start.len()],
        }
    }

    /// Gathers the arrays of `elements`; returns how many values they hold.
    fn gather(&mut self, flat: &Flat<f64>, elements: &[u32]) -> usize {
        let mut count = 0;
        for &e in elements {
            let a = flat.array_of[e as usize];
            if self.offset[a] == usize::MAX {
                self.offset[a] = count;
                count += flat.arrays[a].elements.len();
                self.arrays.push(a);
                self.vrs.push(flat.arrays[a].vr);
            }
        }
        count
    }

    /// The place in `values` of element `e`.
    fn place(&self, flat: &Flat<f64>, e: u32) -> usize {
        let a = flat.array_of[e as usize];
        self.offset[a] + e as usize - flat.arrays[a].elements.start
    }

    fn clear(&mut self) {
        for &a in &self.arrays {
            self.offset[a] = usize::MAX;
        }
        self.arrays.clear();
        self.vrs.clear();
    }
}

pub struct Fmi3Instance {
    instance: InstanceCS,
    layout: Layout,
    /// The values last set, element by element.
    floats_set: Vec<f64>,
    integers_set: Vec<i32>,
    booleans_set: Vec<bool>,
    gathered: Gathered,
}

impl Fmi3Instance {
    pub fn new(instance: InstanceCS, layout: Layout) -> Fmi3Instance {
        Fmi3Instance {
            instance,
            floats_set: layout.float64.start.clone(),
            integers_set: layout.int32.start.clone(),
            booleans_set: layout.boolean.start.clone(),
            gathered: Gathered::new(&layout.float64),
            layout,
        }
    }

    pub fn enter_initialization_mode(&mut self, start: f64, stop: Option<f64>) -> Result<Fmi3Res, Fmi3Error> {
        self.instance.enter_initialization_mode(None, start, stop)
    }

    /// Leaves Initialization Mode for Step Mode (no Event Mode: it is not asked for).
    pub fn exit_initialization_mode(&mut self) -> Result<Fmi3Res, Fmi3Error> {
        self.instance.exit_initialization_mode()
    }

    pub fn get_float64(&mut self, elements: &[u32], values: &mut [f64]) -> Result<Fmi3Res, Fmi3Error> {
        let flat = &self.layout.float64;
        let count = self.gathered.gather(flat, elements);
        let got = self
            .instance
            .get_float64(&self.gathered.vrs, &mut self.gathered.values[..count]);
        if got.is_ok() {
            for (value, &e) in values.iter_mut().zip(elements) {
                *value = self.gathered.values[self.gathered.place(flat, e)];
            }
        }
        self.gathered.clear();
        got
    }

    pub fn set_float64(&mut self, elements: &[u32], values: &[f64]) -> Result<Fmi3Res, Fmi3Error> {
        let flat = &self.layout.float64;
        for (&e, &value) in elements.iter().zip(values) {
            self.floats_set[e as usize] = value;
        }
        let count = self.gathered.gather(flat, elements);
        for &a in &self.gathered.arrays {
            let elements = flat.arrays[a].elements.clone();
            let offset = self.gathered.offset[a];
            self.gathered.values[offset..offset + elements.len()].copy_from_slice(&self.floats_set[elements]);
        }
        let set = self
            .instance
            .set_float64(&self.gathered.vrs, &self.gathered.values[..count]);
        self.gathered.clear();
        set
    }

    pub fn set_int32(&mut self, elements: &[u32], values: &[i32]) -> Result<Fmi3Res, Fmi3Error> {
        let instance = &mut self.instance;
        let values = values.iter().copied();
        set_whole(
            &self.layout.int32,
            &mut self.integers_set,
            elements,
            values,
            |vr, whole| instance.set_int32(&[vr], whole),
        )
    }

    /// Sets Boolean elements (FMI 2.0's integers: nonzero is true).
    pub fn set_boolean(&mut self, elements: &[u32], values: &[i32]) -> Result<Fmi3Res, Fmi3Error> {
        let instance = &mut self.instance;
        let values = values.iter().map(|&v| v != 0);
        set_whole(
            &self.layout.boolean,
            &mut self.booleans_set,
            elements,
            values,
            |vr, whole| instance.set_boolean(&[vr], whole),
        )
    }

    /// One step; the FMU's request to end the simulation is a failure of the step.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<Fmi3Res, Fmi3Failure> {
        let (mut event_handling_needed, mut terminate, mut early_return, mut last_time) =
            (false, false, false, t);
        let stepped = self
            .instance
            .do_step(
                t,
                h,
                true,
                &mut event_handling_needed,
                &mut terminate,
                &mut early_return,
                &mut last_time,
            )
            .map_err(Fmi3Failure::Status)?;
        if terminate {
            return Err(Fmi3Failure::Terminate);
        }
        Ok(stepped)
    }

    /// Back to the state after instantiation: the values set are the start values again.
    pub fn reset(&mut self) -> Result<Fmi3Res, Fmi3Error> {
        self.floats_set.clone_from(&self.layout.float64.start);
        self.integers_set.clone_from(&self.layout.int32.start);
        self.booleans_set.clone_from(&self.layout.boolean.start);
        self.instance.reset()
    }

    pub fn terminate(&mut self) {
        let _ = self.instance.terminate();
    }
}

/// Writes `values` of `elements` into `set` (the values last set) and sends each array
/// they belong to whole, once: set-up calls, off the hot path.
fn set_whole<T: Copy>(
    flat: &Flat<T>,
    set: &mut [T],
    elements: &[u32],
    values: impl Iterator<Item = T>,
    mut send: impl FnMut(u32, &[T]) -> Result<Fmi3Res, Fmi3Error>,
) -> Result<Fmi3Res, Fmi3Error> {
    for (&e, value) in elements.iter().zip(values) {
        set[e as usize] = value;
    }
    let mut arrays: Vec<usize> = elements.iter().map(|&e| flat.array_of[e as usize]).collect();
    arrays.sort_unstable();
    arrays.dedup();
    let mut result = Ok(Fmi3Res::OK);
    for a in arrays {
        let array = &flat.arrays[a];
        result = worse(result, send(array.vr, &set[array.elements.clone()]));
    }
    result
}

/// The first failure of two calls, else a warning if either warned.
fn worse(a: Result<Fmi3Res, Fmi3Error>, b: Result<Fmi3Res, Fmi3Error>) -> Result<Fmi3Res, Fmi3Error> {
    match (a, b) {
        (Err(e), _) | (_, Err(e)) => Err(e),
        (Ok(Fmi3Res::Warning), _) | (_, Ok(Fmi3Res::Warning)) => Ok(Fmi3Res::Warning),
        _ => Ok(Fmi3Res::OK),
    }
}
