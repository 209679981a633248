//! An XML document as a tree of elements, for reading the files other tools write
//! (modelDescription.xml, SystemStructure.ssd, .ssv): names without their namespace
//! prefixes, attributes in document order, text left out.

use xml::reader::{EventReader, XmlEvent};

/// An XML element with its attributes in document order.
#[derive(Clone, Debug, Default)]
pub struct Element {
    pub name: String,
    pub attributes: Vec<(String, String)>,
    pub children: Vec<Element>,
}

impl Element {
    pub fn attribute(&self, name: &str) -> Option<&str> {
        self.attributes
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    pub fn child(&self, name: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.name == name)
    }

    pub fn children_named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Element> {
        self.children.iter().filter(move |c| c.name == name)
    }
}

/// The element tree of an XML document (`file` names it in errors).
pub fn parse_xml(text: &str, file: &str) -> Result<Element, String> {
    let mut stack = vec![Element::default()];
    for event in EventReader::from_str(text) {
        match event.map_err(|e| format!("{file} is not well-formed XML: {e}"))? {
            XmlEvent::StartElement { name, attributes, .. } => stack.push(Element {
                name: name.local_name,
                attributes: attributes
                    .into_iter()
                    .map(|a| (a.name.local_name, a.value))
                    .collect(),
                children: Vec::new(),
            }),
            XmlEvent::EndElement { .. } => {
                let done = stack.pop().expect("balanced elements");
                stack.last_mut().expect("a parent").children.push(done);
            }
            _ => {}
        }
    }
    let mut document = stack.pop().expect("the document");
    document
        .children
        .pop()
        .ok_or_else(|| format!("{file} has no root element"))
}
