//! Units as SSP (`<ssc:Unit>`) and FMI 2.0 (`<Unit>` in UnitDefinitions) define them: a
//! value v in the unit is `factor * v + offset` in the SI base units kg^a m^b ... rad^h.
//! Converting from unit A to unit B goes through the base units:
//! w = (fA v + oA - oB) / fB, i.e. factor fA / fB and offset (oA - oB) / fB.

use super::LinearTransformation;
use crate::xml_tree::Element;

/// The base units' names, in the order of [`UnitDefinition::exponents`].
const BASE_UNITS: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

#[derive(Clone, Debug, PartialEq)]
pub struct UnitDefinition {
    pub name: String,
    /// kg, m, s, A, K, mol, cd, rad.
    pub exponents: [i32; 8],
    pub factor: f64,
    pub offset: f64,
}

impl UnitDefinition {
    /// `<Unit name><BaseUnit kg=.. factor offset/></Unit>`, SSP's or FMI's (a unit without
    /// a BaseUnit is dimensionless with factor 1).
    pub fn read(element: &Element, at: &str) -> Result<UnitDefinition, String> {
        let name = element
            .attribute("name")
            .ok_or_else(|| format!("{at}: a <Unit> has no name"))?;
        let at = format!("{at}: unit '{name}'");
        let base = element.child("BaseUnit");
        let attribute = |key: &str| base.and_then(|b| b.attribute(key));
        let mut exponents = [0; 8];
        for (exponent, key) in exponents.iter_mut().zip(BASE_UNITS) {
            if let Some(text) = attribute(key) {
                *exponent = text
                    .trim()
                    .parse()
                    .map_err(|_| format!("{at}: exponent {key}=\"{text}\" is not an integer"))?;
            }
        }
        let number = |key: &str, default: f64| -> Result<f64, String> {
            attribute(key).map_or(Ok(default), |text| {
                text.trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| format!("{at}: {key}=\"{text}\" is not a finite number"))
            })
        };
        let factor = number("factor", 1.0)?;
        if factor == 0.0 {
            return Err(format!("{at}: factor 0 defines no unit"));
        }
        Ok(UnitDefinition {
            name: name.to_owned(),
            exponents,
            factor,
            offset: number("offset", 0.0)?,
        })
    }

    /// "kg.m2/s2"-like spelling of the base units, for messages.
    fn dimension(&self) -> String {
        let parts: Vec<String> = BASE_UNITS
            .iter()
            .zip(self.exponents)
            .filter(|(_, e)| *e != 0)
            .map(|(name, e)| {
                if e == 1 {
                    name.to_string()
                } else {
                    format!("{name}^{e}")
                }
            })
            .collect();
        if parts.is_empty() {
            "1".into()
        } else {
            parts.join(".")
        }
    }
}

/// The first definition of `name` among `sources`, searched in order.
pub fn find_unit<'a>(name: &str, sources: &[&'a [UnitDefinition]]) -> Option<&'a UnitDefinition> {
    sources
        .iter()
        .find_map(|units| units.iter().find(|u| u.name == name))
}

/// The transformation from values in `from` to values in `to`; Err names both units
/// when their base units differ.
pub fn unit_conversion(from: &UnitDefinition, to: &UnitDefinition) -> Result<LinearTransformation, String> {
    if from.exponents != to.exponents {
        return Err(format!(
            "unit '{}' ({}) cannot be converted to unit '{}' ({})",
            from.name,
            from.dimension(),
            to.name,
            to.dimension()
        ));
    }
    Ok(LinearTransformation {
        factor: from.factor / to.factor,
        offset: (from.offset - to.offset) / to.factor,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit(name: &str, exponents: [i32; 8], factor: f64, offset: f64) -> UnitDefinition {
        UnitDefinition {
            name: name.into(),
            exponents,
            factor,
            offset,
        }
    }

    #[test]
    fn conversions_go_through_the_base_units_and_other_dimensions_are_refused() {
        let rad = unit("rad", [0, 0, 0, 0, 0, 0, 0, 1], 1.0, 0.0);
        let deg = unit("deg", [0, 0, 0, 0, 0, 0, 0, 1], std::f64::consts::PI / 180.0, 0.0);
        assert_eq!(
            unit_conversion(&deg, &rad).unwrap().apply(180.0),
            std::f64::consts::PI
        );
        let kelvin = unit("K", [0, 0, 0, 0, 1, 0, 0, 0], 1.0, 0.0);
        let celsius = unit("degC", [0, 0, 0, 0, 1, 0, 0, 0], 1.0, 273.15);
        let fahrenheit = unit(
            "degF",
            [0, 0, 0, 0, 1, 0, 0, 0],
            5.0 / 9.0,
            273.15 - 32.0 * 5.0 / 9.0,
        );
        assert_eq!(unit_conversion(&celsius, &kelvin).unwrap().apply(25.0), 298.15);
        let boiling = unit_conversion(&celsius, &fahrenheit).unwrap().apply(100.0);
        assert!((boiling - 212.0).abs() < 1e-12, "{boiling}");
        let torque = unit("N.m", [1, 2, -2, 0, 0, 0, 0, 0], 1.0, 0.0);
        assert_eq!(
            unit_conversion(&torque, &deg).unwrap_err(),
            "unit 'N.m' (kg.m^2.s^-2) cannot be converted to unit 'deg' (rad)"
        );
    }
}
