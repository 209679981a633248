//! The FMI 3.0 rules for modelDescription.xml (FMI 3.0.2 section 2.4, with
//! fmi3ModelDescription.xsd and fmi3Variable.xsd): root attributes, element order, the
//! variables (types, names, value references, causality/variability/initial, start
//! values, arrays, declared types and units) and ModelStructure.

use super::xsd::{ValueType, check_order, value_problem};
use crate::xml_tree::Element;
use std::collections::{HashMap, HashSet};

/// Child elements of fmiModelDescription in the order fmi3ModelDescription.xsd requires.
const ELEMENT_ORDER: [&str; 10] = [
    "ModelExchange",
    "CoSimulation",
    "ScheduledExecution",
    "UnitDefinitions",
    "TypeDefinitions",
    "LogCategories",
    "DefaultExperiment",
    "ModelVariables",
    "ModelStructure",
    "Annotations",
];

/// The elements of ModelStructure in the XSD's order, each as often as needed.
const STRUCTURE_ORDER: [&str; 5] = [
    "Output",
    "ContinuousStateDerivative",
    "ClockedState",
    "InitialUnknown",
    "EventIndicator",
];

/// The variable elements, each with the XSD type of its start values (None: any text, a
/// String's; a Clock has no start).
const VARIABLE_TYPES: [(&str, Option<ValueType>); 15] = [
    ("Float32", Some(ValueType::Float)),
    ("Float64", Some(ValueType::Double)),
    ("Int8", Some(ValueType::integer(i8::MIN as i128, i8::MAX as i128))),
    ("UInt8", Some(ValueType::integer(0, u8::MAX as i128))),
    (
        "Int16",
        Some(ValueType::integer(i16::MIN as i128, i16::MAX as i128)),
    ),
    ("UInt16", Some(ValueType::integer(0, u16::MAX as i128))),
    (
        "Int32",
        Some(ValueType::integer(i32::MIN as i128, i32::MAX as i128)),
    ),
    ("UInt32", Some(ValueType::integer(0, u32::MAX as i128))),
    (
        "Int64",
        Some(ValueType::integer(i64::MIN as i128, i64::MAX as i128)),
    ),
    ("UInt64", Some(ValueType::integer(0, u64::MAX as i128))),
    ("Boolean", Some(ValueType::Boolean)),
    ("String", None),
    ("Binary", Some(ValueType::HexBinary)),
    (
        "Enumeration",
        Some(ValueType::integer(i64::MIN as i128, i64::MAX as i128)),
    ),
    ("Clock", None),
];

const CAUSALITIES: [&str; 7] = [
    "parameter",
    "calculatedParameter",
    "input",
    "output",
    "local",
    "independent",
    "structuralParameter",
];

const VARIABILITIES: [&str; 5] = ["constant", "fixed", "tunable", "discrete", "continuous"];

/// A variable with the causality, variability and initial that hold for it, given or
/// by FMI 3.0's defaults.
struct Variable<'a> {
    element: &'a Element,
    reference: Option<u32>,
    /// `<Float64 name="q">`, as problems name it.
    at: String,
    causality: &'a str,
    variability: &'a str,
    /// None where no initial applies (the independent variable, a Clock, an illegal pair).
    initial: Option<&'a str>,
}

impl Variable<'_> {
    fn is_float(&self) -> bool {
        matches!(self.element.name.as_str(), "Float32" | "Float64")
    }

    fn is_clocked(&self) -> bool {
        self.element.attribute("clocks").is_some()
    }

    /// Its start values: the start attribute's list, or the <Start> elements of a
    /// String or Binary (None: no start).
    fn start_values(&self) -> Option<Vec<&str>> {
        match self.element.name.as_str() {
            "String" | "Binary" => {
                let values: Vec<&str> = self
                    .element
                    .children_named("Start")
                    .map(|s| s.attribute("value").unwrap_or(""))
                    .collect();
                (!values.is_empty()).then_some(values)
            }
            _ => Some(self.element.attribute("start")?.split_whitespace().collect()),
        }
    }
}

/// The variables of ModelVariables in document order, and where each value reference is.
struct Variables<'a> {
    list: Vec<Variable<'a>>,
    by_reference: HashMap<u32, usize>,
}

impl<'a> Variables<'a> {
    fn new(list: Vec<Variable<'a>>) -> Self {
        let mut by_reference = HashMap::new();
        for (k, v) in list.iter().enumerate() {
            if let Some(r) = v.reference {
                by_reference.entry(r).or_insert(k);
            }
        }
        Variables { list, by_reference }
    }

    /// The variable whose value reference is `text`.
    fn get(&self, text: &str) -> Option<&Variable<'a>> {
        Some(&self.list[*self.by_reference.get(&text.parse::<u32>().ok()?)?])
    }
}

/// What FMI 3.0 allows of a causality with a variability: its table of allowed
/// combinations (section 2.4.7.4) and that of `initial` (section 2.4.7.5).
enum Combination {
    /// Not allowed, and why.
    Illegal(&'static str),
    /// Allowed, without an initial attribute (the independent variable).
    NoInitial,
    Initial {
        default: &'static str,
        allowed: &'static [&'static str],
    },
}

fn combination(causality: &str, variability: &str) -> Combination {
    const EXACT: Combination = Combination::Initial {
        default: "exact",
        allowed: &["exact"],
    };
    const CALCULATED: Combination = Combination::Initial {
        default: "calculated",
        allowed: &["calculated", "approx"],
    };
    const ANY: Combination = Combination::Initial {
        default: "calculated",
        allowed: &["calculated", "exact", "approx"],
    };
    match (causality, variability) {
        ("independent", "continuous") => Combination::NoInitial,
        ("independent", _) => Combination::Illegal("the independent variable is continuous"),
        (_, "constant") if !matches!(causality, "output" | "local") => Combination::Illegal(
            "a constant never changes, so it is an output or a local: parameters and inputs are what the importer sets",
        ),
        ("parameter" | "structuralParameter" | "calculatedParameter", "discrete" | "continuous") => {
            Combination::Illegal("parameters do not change with time: their variability is fixed or tunable")
        }
        ("input", "fixed" | "tunable") => {
            Combination::Illegal("a fixed or tunable input is a parameter (causality=\"parameter\")")
        }
        ("output", "fixed" | "tunable") => Combination::Illegal(
            "a fixed or tunable output is a calculated parameter (causality=\"calculatedParameter\")",
        ),
        ("parameter" | "structuralParameter" | "input", _) | (_, "constant") => EXACT,
        ("calculatedParameter", _) | ("local", "fixed" | "tunable") => CALCULATED,
        _ => ANY,
    }
}

/// Reports what in the FMI 3.0 description `root` breaks the standard's rules.
pub fn check_description_fmi3(root: &Element, problems: &mut Vec<String>) {
    check_order(root, &ELEMENT_ORDER, false, problems);
    for attribute in ["modelName", "instantiationToken"] {
        if root.attribute(attribute).is_none_or(str::is_empty) {
            problems.push(format!("<fmiModelDescription> has no {attribute}"));
        }
    }
    let Some(model_variables) = root.child("ModelVariables") else {
        problems.push("there is no <ModelVariables>".into());
        return;
    };
    let variables = Variables::new(read_variables(model_variables, problems));
    check_values(root, &variables, problems);
    match root.child("ModelStructure") {
        Some(structure) => check_structure(structure, &variables, problems),
        None => problems.push("there is no <ModelStructure>".into()),
    }
}

/// The variables of `model_variables`, reporting what each says of itself: its type,
/// name, value reference, causality, variability and initial, and whether it has the
/// start values they ask for.
fn read_variables<'a>(model_variables: &'a Element, problems: &mut Vec<String>) -> Vec<Variable<'a>> {
    let mut report = |p: String| problems.push(p);
    let type_names: Vec<&str> = VARIABLE_TYPES.iter().map(|(t, _)| *t).collect();
    let mut names = HashSet::new();
    let mut references: HashMap<u32, &str> = HashMap::new();
    let mut variables = Vec::new();
    for element in &model_variables.children {
        let type_name = element.name.as_str();
        if !type_names.contains(&type_name) {
            report(format!(
                "<{type_name}> in <ModelVariables> is no FMI 3.0 variable ({})",
                type_names.join(", ")
            ));
            continue;
        }
        let name = element.attribute("name").unwrap_or("");
        let at = format!("<{type_name} name=\"{name}\">");
        if !names.insert(name) {
            report(format!("{at}: another variable has this name"));
        }
        for alias in element.children_named("Alias") {
            let alias = alias.attribute("name").unwrap_or("");
            if !names.insert(alias) {
                report(format!(
                    "{at}: <Alias name=\"{alias}\"> repeats a variable's name"
                ));
            }
        }
        let text = element.attribute("valueReference").unwrap_or("");
        let reference = text.parse::<u32>().ok();
        match reference {
            None => report(format!(
                "{at}: valueReference=\"{text}\" is not an xs:unsignedInt"
            )),
            Some(r) => {
                if let Some(other) = references.insert(r, name) {
                    report(format!(
                        "{at}: valueReference=\"{r}\" is also '{other}'s; in FMI 3.0 every variable has a value reference of its own"
                    ));
                }
            }
        }
        let causality = element.attribute("causality").unwrap_or("local");
        let parameter = matches!(
            causality,
            "parameter" | "structuralParameter" | "calculatedParameter"
        );
        let float = matches!(type_name, "Float32" | "Float64");
        let default_variability = if parameter {
            "fixed"
        } else if float {
            "continuous"
        } else {
            "discrete"
        };
        let variability = element.attribute("variability").unwrap_or(default_variability);
        let mut variable = Variable {
            element,
            reference,
            at,
            causality,
            variability,
            initial: None,
        };
        if !CAUSALITIES.contains(&causality) {
            report(format!(
                "{}: causality=\"{causality}\" is not one of {}",
                variable.at,
                CAUSALITIES.join(", ")
            ));
        } else if !VARIABILITIES.contains(&variability) {
            report(format!(
                "{}: variability=\"{variability}\" is not one of {}",
                variable.at,
                VARIABILITIES.join(", ")
            ));
        } else if type_name == "Clock" {
            if !matches!(causality, "input" | "output" | "local") || variability != "discrete" {
                report(format!(
                    "{}: a Clock is discrete, with causality input, output or local, not {causality} and {variability}",
                    variable.at
                ));
            }
        } else {
            variable.initial = initial(&variable, &mut report);
            check_start(&variable, &mut report);
        }
        if variability == "continuous" && !float {
            report(format!(
                "{}: only Float32 and Float64 variables can be continuous",
                variable.at
            ));
        }
        variables.push(variable);
    }
    let independent: Vec<&Variable> = variables
        .iter()
        .filter(|v| v.causality == "independent")
        .collect();
    if independent.len() != 1 {
        report(format!(
            "{} variables have causality=\"independent\"; FMI 3.0 asks for exactly one (usually time)",
            independent.len()
        ));
    }
    for v in independent.iter().filter(|v| !v.is_float()) {
        report(format!(
            "{}: the independent variable is a Float32 or Float64",
            v.at
        ));
    }
    variables
}

/// The initial that holds for `v` (its own or the default of its causality and
/// variability), reporting an illegal combination or an initial FMI 3.0 does not allow.
fn initial<'a>(v: &Variable<'a>, report: &mut dyn FnMut(String)) -> Option<&'a str> {
    let (at, causality, variability) = (&v.at, v.causality, v.variability);
    let given = v.element.attribute("initial");
    match combination(causality, variability) {
        Combination::Illegal(why) => {
            report(format!(
                "{at}: causality=\"{causality}\" with variability=\"{variability}\" is not allowed: {why}"
            ));
            None
        }
        Combination::NoInitial => {
            if given.is_some() {
                report(format!("{at}: the independent variable has no initial attribute"));
            }
            None
        }
        Combination::Initial { default, allowed } => {
            let initial = given.unwrap_or(default);
            if !allowed.contains(&initial) {
                report(format!(
                    "{at}: initial=\"{initial}\" is not allowed with causality=\"{causality}\" and variability=\"{variability}\", only {}",
                    allowed.join(" or ")
                ));
            }
            Some(initial)
        }
    }
}

/// `v` has a start exactly when its initial asks for one (exact and approx do; the
/// independent variable and calculated ones have none).
fn check_start(v: &Variable, report: &mut dyn FnMut(String)) {
    let at = &v.at;
    let has_start = v.start_values().is_some();
    match v.initial {
        _ if v.causality == "independent" && has_start => report(format!(
            "{at}: the independent variable has no start value (fmi3EnterInitializationMode's startTime is its start)"
        )),
        Some("calculated") if has_start => {
            report(format!("{at}: initial=\"calculated\" takes no start value"))
        }
        Some(initial @ ("exact" | "approx")) if !has_start => report(format!(
            "{at}: initial=\"{initial}\" (causality=\"{}\", variability=\"{}\") needs a start value",
            v.causality, v.variability
        )),
        _ => {}
    }
}

/// Each variable's arrays and start values, its declared type and units, and the
/// variables its derivative, clocks and previous attributes name.
fn check_values(root: &Element, variables: &Variables, problems: &mut Vec<String>) {
    let mut report = |p: String| problems.push(p);
    // Each unit with the names of its display units.
    let units: HashMap<&str, HashSet<&str>> = root
        .child("UnitDefinitions")
        .map(|u| {
            u.children_named("Unit")
                .map(|unit| {
                    let display = unit
                        .children_named("DisplayUnit")
                        .filter_map(|d| d.attribute("name"))
                        .collect();
                    (unit.attribute("name").unwrap_or(""), display)
                })
                .collect()
        })
        .unwrap_or_default();
    let definitions = root
        .child("TypeDefinitions")
        .map_or(&[][..], |t| t.children.as_slice());
    let types: HashMap<&str, &Element> = definitions
        .iter()
        .map(|d| (d.attribute("name").unwrap_or(""), d))
        .collect();
    for definition in definitions {
        if let Some(unit) = definition.attribute("unit")
            && !units.contains_key(unit)
        {
            report(format!(
                "<{} name=\"{}\">: unit=\"{unit}\" is not declared in <UnitDefinitions>",
                definition.name,
                definition.attribute("name").unwrap_or("")
            ));
        }
    }
    for v in &variables.list {
        let (at, element) = (&v.at, v.element);
        let type_name = element.name.as_str();
        check_array(v, variables, &mut report);
        let declared = element.attribute("declaredType");
        let definition = declared.and_then(|t| types.get(t));
        match (declared, definition) {
            (Some(t), None) => report(format!(
                "{at}: declaredType=\"{t}\" is not defined in <TypeDefinitions>"
            )),
            (Some(t), Some(d)) if d.name != format!("{type_name}Type") => report(format!(
                "{at}: declaredType=\"{t}\" is a <{}>; a {type_name} needs a <{type_name}Type>",
                d.name
            )),
            (None, _) if type_name == "Enumeration" => report(format!(
                "{at}: an Enumeration needs a declaredType (its items are in <TypeDefinitions>)"
            )),
            _ => {}
        }
        if let Some(unit) = element.attribute("unit")
            && !units.contains_key(unit)
        {
            report(format!(
                "{at}: unit=\"{unit}\" is not declared in <UnitDefinitions>"
            ));
        }
        let unit = element
            .attribute("unit")
            .or_else(|| definition?.attribute("unit"));
        let display_units = std::iter::once(element)
            .chain(element.children_named("Alias"))
            .filter_map(|e| e.attribute("displayUnit"));
        for display in display_units {
            match unit {
                None => report(format!("{at}: displayUnit=\"{display}\" needs a unit")),
                Some(unit) if !units.get(unit).is_some_and(|d| d.contains(display)) => report(format!(
                    "{at}: displayUnit=\"{display}\" is no <DisplayUnit> of unit \"{unit}\""
                )),
                _ => {}
            }
        }
        if let Some(state) = element.attribute("derivative") {
            match variables.get(state) {
                None => report(format!("{at}: derivative=\"{state}\" names no variable")),
                Some(s) if !s.is_float() => report(format!(
                    "{at}: derivative=\"{state}\" names {}, but a state is a Float32 or Float64",
                    s.at
                )),
                _ => {}
            }
        }
        for clock in element.attribute("clocks").unwrap_or("").split_whitespace() {
            if variables.get(clock).is_none_or(|c| c.element.name != "Clock") {
                report(format!(
                    "{at}: clocks lists {clock}, which is no Clock's valueReference"
                ));
            }
        }
        if let Some(previous) = element.attribute("previous")
            && variables.get(previous).is_none()
        {
            report(format!("{at}: previous=\"{previous}\" names no variable"));
        }
    }
}

/// `v`'s Dimension elements (each a positive start, or the valueReference of a UInt64
/// structural parameter or constant) and its start values: one per element of the
/// array, or one for them all (section 2.4.7.5), each of the variable's XSD type.
fn check_array(v: &Variable, variables: &Variables, report: &mut dyn FnMut(String)) {
    let at = &v.at;
    let dimensions: Vec<&Element> = v.element.children_named("Dimension").collect();
    if !dimensions.is_empty() && v.element.name == "Clock" {
        report(format!("{at}: a Clock is a scalar and has no <Dimension>"));
    }
    if !dimensions.is_empty() && v.causality == "structuralParameter" {
        report(format!(
            "{at}: a structural parameter is a scalar and has no <Dimension>"
        ));
    }
    // The number of elements; None when a dimension's size is unknown.
    let mut size = Some(1u64);
    for dimension in dimensions.iter() {
        let length = match (
            dimension.attribute("start"),
            dimension.attribute("valueReference"),
        ) {
            (Some(start), None) => start.parse::<u64>().ok().filter(|n| *n > 0).or_else(|| {
                report(format!(
                    "{at}: <Dimension start=\"{start}\"> is not a positive integer"
                ));
                None
            }),
            (None, Some(reference)) => match variables.get(reference) {
                Some(s)
                    if s.element.name == "UInt64"
                        && (s.causality == "structuralParameter" || s.variability == "constant") =>
                {
                    let start = s.element.attribute("start").unwrap_or("");
                    start.parse::<u64>().ok().filter(|n| *n > 0).or_else(|| {
                        report(format!(
                            "{at}: <Dimension valueReference=\"{reference}\"> names {}, whose start=\"{start}\" is not a positive integer",
                            s.at
                        ));
                        None
                    })
                }
                found => {
                    let named = found.map_or("no variable".to_owned(), |s| s.at.clone());
                    report(format!(
                        "{at}: <Dimension valueReference=\"{reference}\"> names {named}; a dimension's size is a UInt64 structural parameter or constant"
                    ));
                    None
                }
            },
            _ => {
                report(format!(
                    "{at}: a <Dimension> has either a start or a valueReference attribute"
                ));
                None
            }
        };
        size = size.zip(length).and_then(|(size, n)| size.checked_mul(n));
    }
    let Some(values) = v.start_values() else {
        return;
    };
    let count = values.len() as u64;
    if dimensions.is_empty() && count != 1 {
        report(format!("{at}: a scalar has one start value, not {count}"));
    } else if let Some(size) = size
        && !dimensions.is_empty()
        && count != 1
        && count != size
    {
        report(format!(
            "{at}: {count} start values for an array whose <Dimension> elements give it {size} elements (or one value for them all)"
        ));
    }
    let value_type = VARIABLE_TYPES
        .iter()
        .find(|(t, _)| *t == v.element.name)
        .and_then(|(_, value_type)| *value_type);
    for value in values {
        if let Some(problem) = value_type.and_then(|t| value_problem(t, value)) {
            report(format!("{at}: start value \"{value}\" {problem}"));
        }
    }
}

/// ModelStructure: each element names a variable of its kind, with dependencies on the
/// knowns FMI 3.0 allows (section 2.4.8); every output is an Output once, in the order
/// of ModelVariables; InitialUnknown lists exactly the unknowns of initialization.
fn check_structure(structure: &Element, variables: &Variables, problems: &mut Vec<String>) {
    check_order(structure, &STRUCTURE_ORDER, true, problems);
    let mut report = |p: String| problems.push(p);
    let listed = |kind: &'static str| -> Vec<&Variable> {
        structure
            .children_named(kind)
            .filter_map(|u| variables.get(u.attribute("valueReference").unwrap_or("")))
            .collect()
    };
    // The continuous states (named by a derivative) and the clocked states.
    let mut states: HashSet<u32> = variables
        .list
        .iter()
        .filter_map(|v| v.element.attribute("derivative")?.parse().ok())
        .collect();
    states.extend(listed("ClockedState").iter().filter_map(|v| v.reference));
    for unknown in structure
        .children
        .iter()
        .filter(|u| STRUCTURE_ORDER.contains(&u.name.as_str()))
    {
        let kind = unknown.name.as_str();
        let reference = unknown.attribute("valueReference").unwrap_or("");
        let at = format!("<{kind} valueReference=\"{reference}\">");
        let Some(v) = variables.get(reference) else {
            report(format!("{at} names no variable"));
            continue;
        };
        let what = match kind {
            "Output" if v.causality != "output" => Some("an output"),
            "ContinuousStateDerivative" if v.element.attribute("derivative").is_none() => {
                Some("a variable with a derivative attribute")
            }
            "ClockedState"
                if v.variability != "discrete"
                    || !v.is_clocked()
                    || v.element.attribute("previous").is_none()
                    || v.element.name == "Clock" =>
            {
                Some("a discrete clocked variable with a previous attribute, and no Clock")
            }
            "ContinuousStateDerivative" | "EventIndicator"
                if !v.is_float() || v.variability != "continuous" =>
            {
                Some("a continuous Float32 or Float64")
            }
            _ => None,
        };
        if let Some(what) = what {
            report(format!(
                "{at} names {} (causality=\"{}\", variability=\"{}\"), which is not {what}",
                v.at, v.causality, v.variability
            ));
        }
        check_dependencies(unknown, &at, v, &states, variables, &mut report);
    }

    let outputs: Vec<&Variable> = variables
        .list
        .iter()
        .filter(|v| v.causality == "output")
        .collect();
    let listed_outputs: Vec<u32> = listed("Output").iter().filter_map(|v| v.reference).collect();
    let mut once = true;
    for output in &outputs {
        let times = listed_outputs
            .iter()
            .filter(|r| Some(**r) == output.reference)
            .count();
        if times != 1 {
            once = false;
            report(format!(
                "output {} has {times} <Output> elements in <ModelStructure>; every output has one",
                output.at
            ));
        }
    }
    let order: Vec<u32> = outputs.iter().filter_map(|v| v.reference).collect();
    let listed_order: Vec<u32> = listed_outputs
        .iter()
        .copied()
        .filter(|r| order.contains(r))
        .collect();
    if once && listed_order != order {
        report(format!(
            "the <Output> elements list the valueReferences {listed_order:?}; ModelVariables has the outputs in the order {order:?}"
        ));
    }

    // Section 2.4.8: the unknowns of initialization, which InitialUnknown lists (clocked
    // variables the FMU initializes may join them).
    let derivatives = listed("ContinuousStateDerivative");
    let derivative_states: HashSet<u32> = derivatives
        .iter()
        .filter_map(|d| d.element.attribute("derivative")?.parse().ok())
        .collect();
    let unknown_start = |v: &Variable| matches!(v.initial, Some("approx" | "calculated"));
    let required = |v: &Variable| {
        (v.causality == "output" && unknown_start(v) && !v.is_clocked())
            || v.causality == "calculatedParameter"
            || (unknown_start(v)
                && (derivatives.iter().any(|d| d.reference == v.reference)
                    || v.reference.is_some_and(|r| derivative_states.contains(&r))))
    };
    let mut initial_unknowns = HashSet::new();
    for v in listed("InitialUnknown") {
        if !initial_unknowns.insert(v.reference) {
            report(format!("{} is an <InitialUnknown> twice", v.at));
        } else if !required(v) && !v.is_clocked() {
            report(format!(
                "<InitialUnknown valueReference=\"{}\"> names {} (causality=\"{}\", initial=\"{}\"), which is no unknown of initialization: outputs, continuous states and their derivatives with initial=\"approx\" or \"calculated\", calculated parameters and clocked variables are",
                v.reference.unwrap_or_default(),
                v.at,
                v.causality,
                v.initial.unwrap_or("")
            ));
        }
    }
    for v in variables
        .list
        .iter()
        .filter(|v| required(v) && !initial_unknowns.contains(&v.reference))
    {
        report(format!(
            "{} (causality=\"{}\", initial=\"{}\") has no <InitialUnknown> in <ModelStructure>",
            v.at,
            v.causality,
            v.initial.unwrap_or("")
        ));
    }
}

/// The dependencies of `unknown` (`at`, naming `v`) are knowns of its kind and
/// dependenciesKind, if given, has one kind each, of those its kind allows.
fn check_dependencies(
    unknown: &Element,
    at: &str,
    v: &Variable,
    states: &HashSet<u32>,
    variables: &Variables,
    report: &mut dyn FnMut(String),
) {
    let initialization = unknown.name == "InitialUnknown";
    // FMI 3.0 names the knowns of these lists only; a ClockedState's or an
    // EventIndicator's dependencies (for debugging, it says) may name any variable.
    let (known, knowns): (&dyn Fn(&Variable) -> bool, &str) = match unknown.name.as_str() {
        "InitialUnknown" => (
            &|k| matches!(k.causality, "input" | "independent") || k.initial == Some("exact"),
            "inputs, the independent variable and variables with initial=\"exact\"",
        ),
        "Output" | "ContinuousStateDerivative" => (
            &|k| {
                matches!(k.causality, "input" | "parameter" | "independent")
                    || k.reference.is_some_and(|r| states.contains(&r))
            },
            "inputs, parameters, states and the independent variable",
        ),
        _ => (&|_| true, ""),
    };
    let Some(dependencies) = unknown.attribute("dependencies") else {
        if unknown.attribute("dependenciesKind").is_some() {
            report(format!(
                "{at}: dependenciesKind needs a dependencies attribute, one known per kind"
            ));
        }
        return;
    };
    let dependencies: Vec<&str> = dependencies.split_whitespace().collect();
    for d in &dependencies {
        match variables.get(d) {
            None => report(format!("{at}: dependencies lists {d}, which names no variable")),
            Some(k) if !known(k) => report(format!(
                "{at}: dependencies lists {d}, {} (causality=\"{}\"); an {} depends on {knowns}",
                k.at, k.causality, unknown.name
            )),
            _ => {}
        }
    }
    let Some(kinds) = unknown.attribute("dependenciesKind") else {
        return;
    };
    let kinds: Vec<&str> = kinds.split_whitespace().collect();
    if kinds.len() != dependencies.len() {
        report(format!(
            "{at}: dependenciesKind has {} entries, dependencies {}: each dependency has its kind",
            kinds.len(),
            dependencies.len()
        ));
    }
    let allowed: &[&str] = match (initialization, v.is_float()) {
        (_, false) => &["dependent"],
        (true, true) => &["dependent", "constant"],
        (false, true) => &["dependent", "constant", "fixed", "tunable", "discrete"],
    };
    for kind in kinds.iter().filter(|k| !allowed.contains(k)) {
        report(format!(
            "{at}: dependenciesKind \"{kind}\" is not allowed here, only {}",
            allowed.join(", ")
        ));
    }
}
