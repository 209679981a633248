//! FMU states (fmi2GetFMUstate, fmi3GetFMUState) and their byte serialization. Every value is stored
//! bit for bit, so a round trip reproduces the simulation exactly. A state names the
//! FMU it belongs to (unit kind and GUID), and its serialized form carries a
//! versioned header and a checksum, so that a state of another FMU, of another
//! version, truncated or corrupted is refused, saying what did not match.
//!
//! Layout, little-endian: magic "robofmu\0", format version u16, unit kind u8, GUID
//! length u16 and bytes, the counts of reals, integers and booleans (u32 each), the
//! FMI state u8, time f64, has-stop-time u8, stop time f64, outputs-stale u8, the
//! reals (f64), integers (i32), booleans (u8), then the first 8 bytes of the SHA-256
//! of everything before.

use super::state_machine::State;
use crate::contract::{UnitKind, Values};
use sha2::{Digest, Sha256};

const MAGIC: &[u8; 8] = b"robofmu\0";
const VERSION: u16 = 2;
const CHECKSUM_BYTES: usize = 8;

/// Which FMU a state belongs to.
#[derive(Clone, Debug, PartialEq)]
pub struct Owner {
    pub kind: UnitKind,
    pub guid: String,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    pub owner: Owner,
    pub state: State,
    pub time: f64,
    pub stop_time: Option<f64>,
    pub outputs_stale: bool,
    pub values: Values,
}

const STATES: [State; 6] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::Terminated,
    State::Error,
    State::Fatal,
];

impl Snapshot {
    fn header_size(&self) -> usize {
        MAGIC.len() + 2 + 1 + 2 + self.owner.guid.len() + 3 * 4
    }

    pub fn serialized_size(&self) -> usize {
        let v = &self.values;
        self.header_size()
            + 1
            + 8
            + 1
            + 8
            + 1
            + 8 * v.reals.len()
            + 4 * v.integers.len()
            + v.booleans.len()
            + CHECKSUM_BYTES
    }

    pub fn serialize(&self, out: &mut [u8]) -> Result<(), String> {
        let size = self.serialized_size();
        if out.len() < size {
            return Err(format!(
                "the buffer holds {} bytes; the FMU state needs {size}",
                out.len()
            ));
        }
        let mut w = Writer { out, at: 0 };
        let v = &self.values;
        w.put(MAGIC);
        w.put(&VERSION.to_le_bytes());
        w.put(&[kind_code(self.owner.kind)]);
        w.put(&(self.owner.guid.len() as u16).to_le_bytes());
        w.put(self.owner.guid.as_bytes());
        for len in [v.reals.len(), v.integers.len(), v.booleans.len()] {
            w.put(&(len as u32).to_le_bytes());
        }
        w.put(&[STATES
            .iter()
            .position(|s| *s == self.state)
            .expect("every state listed") as u8]);
        w.put(&self.time.to_le_bytes());
        w.put(&[self.stop_time.is_some() as u8]);
        w.put(&self.stop_time.unwrap_or(0.0).to_le_bytes());
        w.put(&[self.outputs_stale as u8]);
        v.reals.iter().for_each(|x| w.put(&x.to_le_bytes()));
        v.integers.iter().for_each(|x| w.put(&x.to_le_bytes()));
        v.booleans.iter().for_each(|x| w.put(&[*x as u8]));
        let checksum = checksum(&w.out[..w.at]);
        w.put(&checksum);
        Ok(())
    }

    /// Reads bytes written by [`Snapshot::serialize`] into `self`, whose owner and
    /// value stores are this FMU's.
    pub fn deserialize(&mut self, bytes: &[u8]) -> Result<(), String> {
        let mut r = Reader { bytes, at: 0 };
        if r.take(MAGIC.len()) != Some(MAGIC.as_slice()) {
            return Err("not a serialized robofmu FMU state (no robofmu header)".into());
        }
        let truncated = || format!("the serialized FMU state is truncated ({} bytes)", bytes.len());
        let version = r.u16().ok_or_else(truncated)?;
        if version != VERSION {
            return Err(format!(
                "a serialized FMU state of format version {version}; this FMU reads version {VERSION}"
            ));
        }
        let code = r.byte().ok_or_else(truncated)?;
        let kind = UnitKind::ALL.get(code as usize).copied();
        if kind != Some(self.owner.kind) {
            return Err(format!(
                "a serialized FMU state of {}; this FMU is a {}",
                kind.map_or(format!("an unknown unit kind ({code})"), |k| format!(
                    "a {k} unit"
                )),
                self.owner.kind
            ));
        }
        let guid_len = r.u16().ok_or_else(truncated)? as usize;
        let guid = r.take(guid_len).ok_or_else(truncated)?;
        if guid != self.owner.guid.as_bytes() {
            return Err(format!(
                "a serialized FMU state of the FMU with GUID {}; this FMU's GUID is {}",
                String::from_utf8_lossy(guid),
                self.owner.guid
            ));
        }
        let header_size = self.header_size();
        let v = &mut self.values;
        let lengths = [v.reals.len(), v.integers.len(), v.booleans.len()];
        let mut given = [0usize; 3];
        for g in &mut given {
            *g = r.u32().ok_or_else(truncated)? as usize;
        }
        if given != lengths {
            return Err(format!(
                "a serialized FMU state of {} reals, {} integers and {} booleans; this FMU has {}, {} and {}",
                given[0], given[1], given[2], lengths[0], lengths[1], lengths[2]
            ));
        }
        let expected =
            header_size + 1 + 8 + 1 + 8 + 1 + 8 * lengths[0] + 4 * lengths[1] + lengths[2] + CHECKSUM_BYTES;
        if bytes.len() != expected {
            return Err(format!(
                "the serialized FMU state has {} bytes; one of this FMU has {expected}",
                bytes.len()
            ));
        }
        let (body, sum) = bytes.split_at(expected - CHECKSUM_BYTES);
        if checksum(body) != sum {
            return Err(
                "the serialized FMU state is corrupted: its checksum does not match its contents".into(),
            );
        }
        let corrupt =
            |field: &str, value: u8| format!("the serialized FMU state is corrupted: {field} holds {value}");
        let flag = |field: &str, value: u8| match value {
            0 => Ok(false),
            1 => Ok(true),
            _ => Err(corrupt(field, value)),
        };
        let code = r.byte().ok_or_else(truncated)?;
        self.state = *STATES
            .get(code as usize)
            .ok_or_else(|| corrupt("the FMI state", code))?;
        self.time = r.f64().ok_or_else(truncated)?;
        let has_stop = flag("has-stop-time", r.byte().ok_or_else(truncated)?)?;
        let stop = r.f64().ok_or_else(truncated)?;
        self.stop_time = has_stop.then_some(stop);
        self.outputs_stale = flag("outputs-stale", r.byte().ok_or_else(truncated)?)?;
        for x in &mut v.reals {
            *x = r.f64().ok_or_else(truncated)?;
        }
        for x in &mut v.integers {
            *x = r.u32().ok_or_else(truncated)? as i32;
        }
        for x in &mut v.booleans {
            *x = flag("a Boolean", r.byte().ok_or_else(truncated)?)?;
        }
        Ok(())
    }
}

fn kind_code(kind: UnitKind) -> u8 {
    UnitKind::ALL
        .iter()
        .position(|&k| k == kind)
        .expect("every kind listed") as u8
}

fn checksum(bytes: &[u8]) -> [u8; CHECKSUM_BYTES] {
    let digest = Sha256::digest(bytes);
    digest[..CHECKSUM_BYTES]
        .try_into()
        .expect("a SHA-256 has 32 bytes")
}

struct Writer<'a> {
    out: &'a mut [u8],
    at: usize,
}

impl Writer<'_> {
    fn put(&mut self, bytes: &[u8]) {
        self.out[self.at..self.at + bytes.len()].copy_from_slice(bytes);
        self.at += bytes.len();
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take(&mut self, n: usize) -> Option<&[u8]> {
        let slice = self.bytes.get(self.at..self.at.checked_add(n)?)?;
        self.at += n;
        Some(slice)
    }
    fn byte(&mut self) -> Option<u8> {
        Some(self.take(1)?[0])
    }
    fn u16(&mut self) -> Option<u16> {
        Some(u16::from_le_bytes(self.take(2)?.try_into().ok()?))
    }
    fn u32(&mut self) -> Option<u32> {
        Some(u32::from_le_bytes(self.take(4)?.try_into().ok()?))
    }
    fn f64(&mut self) -> Option<f64> {
        Some(f64::from_le_bytes(self.take(8)?.try_into().ok()?))
    }
}
