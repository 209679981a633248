//! The system's connections resolved to variables (with the conversion between the
//! units of their ends), and the order of a Gauss-Seidel sweep: a component comes after every component whose direct-feedthrough outputs
//! it reads. A cycle of such dependencies is an algebraic loop; it is broken
//! deterministically by reading one of its connections from the previous step.

use super::component::{Component, ValueType};
use crate::ssp::{Connection, LinearTransformation, SystemDescription, find_unit, unit_conversion};

/// One connection: output `output` of component `from` drives input `input` of `to`
/// as `factor * value + offset`.
#[derive(Clone, Debug)]
pub struct Link {
    pub from: usize,
    pub output: usize,
    pub to: usize,
    pub input: usize,
    pub factor: f64,
    pub offset: f64,
    /// The source output depends directly on a connected input of its component.
    pub feedthrough: bool,
    /// Read from the previous step in the sweep (it breaks an algebraic loop).
    pub delayed: bool,
}

pub struct Wiring {
    pub links: Vec<Link>,
    /// The Gauss-Seidel order of the components.
    pub order: Vec<usize>,
    /// One message per algebraic loop broken.
    pub broken_loops: Vec<String>,
}

pub fn wire(system: &SystemDescription, components: &[Component]) -> Result<Wiring, String> {
    let index_of = |name: &str| -> Result<usize, String> {
        components
            .iter()
            .position(|c| c.name == name)
            .ok_or_else(|| format!("a connection names component '{name}', which the system does not have"))
    };
    let mut links = Vec::new();
    for c in &system.connections {
        let from = index_of(&c.start_element)?;
        let to = index_of(&c.end_element)?;
        let resolve = |component: usize, name: &str, causality: &str| -> Result<usize, String> {
            let model = &components[component].model;
            let k = model.index(name).ok_or_else(|| {
                format!(
                    "connection {}.{} -> {}.{}: component '{}' has no variable '{name}'",
                    c.start_element,
                    c.start_connector,
                    c.end_element,
                    c.end_connector,
                    components[component].name
                )
            })?;
            let variable = &model.variables[k];
            if variable.causality != causality {
                return Err(format!(
                    "connection {}.{} -> {}.{}: '{}.{name}' is {}, not an {causality}",
                    c.start_element,
                    c.start_connector,
                    c.end_element,
                    c.end_connector,
                    components[component].name,
                    variable.causality
                ));
            }
            if variable.value_type != ValueType::Real {
                return Err(format!(
                    "connection {}.{} -> {}.{}: '{}.{name}' is {:?}; only Real connections are supported",
                    c.start_element,
                    c.start_connector,
                    c.end_element,
                    c.end_connector,
                    components[component].name,
                    variable.value_type
                ));
            }
            Ok(k)
        };
        let output = resolve(from, &c.start_connector, "output")?;
        let input = resolve(to, &c.end_connector, "input")?;
        if let Some(other) = links.iter().find(|l: &&Link| l.to == to && l.input == input) {
            return Err(format!(
                "input {}.{} is connected twice (also from {}.{})",
                c.end_element,
                c.end_connector,
                components[other.from].name,
                components[other.from].model.variables[other.output].name
            ));
        }
        let transformation = transformation(system, components, c, [(from, output), (to, input)])?;
        links.push(Link {
            from,
            output,
            to,
            input,
            factor: transformation.factor,
            offset: transformation.offset,
            feedthrough: false,
            delayed: false,
        });
    }
    // An output is direct feedthrough when it depends on an input that is connected.
    for k in 0..links.len() {
        let link = &links[k];
        let connected: Vec<usize> = links
            .iter()
            .filter(|l| l.to == link.from)
            .map(|l| l.input)
            .collect();
        links[k].feedthrough = components[link.from]
            .model
            .depends_on_any(link.output, &connected);
    }
    let broken_loops = break_loops(&mut links, components);
    let order = sweep_order(&links, components.len());
    Ok(Wiring {
        links,
        order,
        broken_loops,
    })
}

/// The unit of a connection's end (variable k of component c): its connector's in the
/// SSD, else the variable's; the two must not differ.
fn end_unit(
    system: &SystemDescription,
    components: &[Component],
    (c, k): (usize, usize),
    at: &str,
) -> Result<Option<String>, String> {
    let variable = &components[c].model.variables[k];
    let connector = system
        .components
        .iter()
        .find(|e| e.name == components[c].name)
        .and_then(|e| e.connectors.iter().find(|k| k.name == variable.name))
        .and_then(|k| k.unit.clone());
    match (connector, &variable.unit) {
        (Some(declared), Some(own)) if declared != *own => Err(format!(
            "{at}: the SSD gives connector {}.{} unit '{declared}', but the FMU declares it in '{own}'",
            components[c].name, variable.name
        )),
        (connector, own) => Ok(connector.or_else(|| own.clone())),
    }
}

/// What a connection applies to the value it carries: its LinearTransformation, or the
/// conversion between the units of its ends (looked up in the FMUs' UnitDefinitions,
/// then the SSD's Units), not both.
fn transformation(
    system: &SystemDescription,
    components: &[Component],
    c: &Connection,
    ends: [(usize, usize); 2],
) -> Result<LinearTransformation, String> {
    let at = format!(
        "connection {}.{} -> {}.{}",
        c.start_element, c.start_connector, c.end_element, c.end_connector
    );
    let from = end_unit(system, components, ends[0], &at)?;
    let to = end_unit(system, components, ends[1], &at)?;
    let conversion = match (&from, &to) {
        (Some(from), Some(to)) if from != to && !c.suppress_unit_conversion => {
            let definition = |unit: &str, (k, _): (usize, usize)| {
                find_unit(unit, &[&components[k].model.units, &system.units]).ok_or_else(|| {
                    format!(
                        "{at} joins '{from}' to '{to}', and unit '{unit}' is not defined (in the FMU's UnitDefinitions or the SSD's Units), so it cannot be converted; define it, or give the connection suppressUnitConversion=\"true\""
                    )
                })
            };
            Some(
                unit_conversion(definition(from, ends[0])?, definition(to, ends[1])?)
                    .map_err(|e| format!("{at}: {e}"))?,
            )
        }
        _ => None,
    };
    match (c.transformation, conversion) {
        (Some(_), Some(_)) => Err(format!(
            "{at} has a LinearTransformation and joins '{}' to '{}': give it suppressUnitConversion=\"true\" for the transformation alone, or drop the transformation for the unit conversion",
            from.unwrap_or_default(),
            to.unwrap_or_default()
        )),
        (one, other) => Ok(one.or(other).unwrap_or(LinearTransformation::IDENTITY)),
    }
}

/// Component edges a -> b (a must be evaluated before b) of the links not delayed.
fn edges(links: &[Link]) -> Vec<(usize, usize)> {
    let mut edges: Vec<(usize, usize)> = links
        .iter()
        .filter(|l| l.feedthrough && !l.delayed)
        .map(|l| (l.from, l.to))
        .collect();
    edges.sort_unstable();
    edges.dedup();
    edges
}

/// A cycle of components (first = last left out), if the edges have one; searched
/// from the lowest component index, so the result is deterministic.
fn find_cycle(edges: &[(usize, usize)], count: usize) -> Option<Vec<usize>> {
    // 0 unvisited, 1 on the path, 2 done.
    fn visit(
        node: usize,
        edges: &[(usize, usize)],
        state: &mut [u8],
        path: &mut Vec<usize>,
    ) -> Option<Vec<usize>> {
        state[node] = 1;
        path.push(node);
        for &(_, next) in edges.iter().filter(|(a, _)| *a == node) {
            match state[next] {
                1 => {
                    let start = path.iter().position(|&p| p == next).expect("on the path");
                    return Some(path[start..].to_vec());
                }
                0 => {
                    if let Some(cycle) = visit(next, edges, state, path) {
                        return Some(cycle);
                    }
                }
                _ => {}
            }
        }
        path.pop();
        state[node] = 2;
        None
    }
    let mut state = vec![0u8; count];
    (0..count).find_map(|start| {
        if state[start] == 0 {
            visit(start, edges, &mut state, &mut Vec::new())
        } else {
            None
        }
    })
}

/// Delays one edge of every cycle until none is left; returns what was broken. The
/// edge chosen first is one whose source declares no dependencies (FMI reads that as
/// depending on every input, often more than the FMU does), then the first in the
/// cycle from its lowest component.
fn break_loops(links: &mut [Link], components: &[Component]) -> Vec<String> {
    let mut messages = Vec::new();
    while let Some(cycle) = find_cycle(&edges(links), components.len()) {
        let hops: Vec<(usize, usize)> = (0..cycle.len())
            .map(|k| (cycle[k], cycle[(k + 1) % cycle.len()]))
            .collect();
        let undeclared = |&(a, b): &(usize, usize)| {
            links.iter().any(|l| {
                l.from == a
                    && l.to == b
                    && l.feedthrough
                    && components[a].model.variables[l.output].dependencies.is_none()
            })
        };
        let cut = hops.iter().copied().find(undeclared).unwrap_or(hops[0]);
        let path: Vec<String> = hops
            .iter()
            .map(|&(a, b)| {
                let l = links
                    .iter()
                    .find(|l| l.from == a && l.to == b && l.feedthrough && !l.delayed)
                    .expect("an edge of the cycle");
                format!(
                    "{}.{} -> {}.{}",
                    components[a].name,
                    components[a].model.variables[l.output].name,
                    components[b].name,
                    components[b].model.variables[l.input].name
                )
            })
            .collect();
        let why = if undeclared(&cut) {
            format!(
                " ({}'s outputs declare no dependencies, which FMI reads as depending on every input)",
                components[cut.0].name
            )
        } else {
            String::new()
        };
        messages.push(format!(
            "algebraic loop {}: broken by a one-step delay on {} -> {}{why}",
            path.join(", "),
            components[cut.0].name,
            components[cut.1].name
        ));
        for l in links.iter_mut().filter(|l| l.from == cut.0 && l.to == cut.1) {
            l.delayed = true;
        }
    }
    messages
}

/// A topological order of the components over the edges left, ties in document order.
fn sweep_order(links: &[Link], count: usize) -> Vec<usize> {
    let edges = edges(links);
    let mut pending: Vec<usize> = (0..count)
        .map(|b| edges.iter().filter(|(_, to)| *to == b).count())
        .collect();
    let mut order = Vec::with_capacity(count);
    let mut done = vec![false; count];
    while order.len() < count {
        let next = (0..count)
            .find(|&c| !done[c] && pending[c] == 0)
            .expect("the loops are broken, so the edges are acyclic");
        done[next] = true;
        order.push(next);
        for &(_, to) in edges.iter().filter(|(from, _)| *from == next) {
            pending[to] -= 1;
        }
    }
    order
}
