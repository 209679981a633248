//! A URDF document split into its top-level elements by byte span (the `xmlparser`
//! tokenizer, which allocates nothing), so that urdf-rs reads the links and joints in
//! small batches: the memory reading takes stays proportional to a batch, and the time
//! to the file's length, whatever the size of the robot or of its `<visual>` meshes.

use super::ModelError;
use super::input_limits::{MAX_URDF_BYTES, check_name};
use std::borrow::Cow;

/// Links and joints urdf-rs reads at a time.
const BATCH: usize = 256;

pub struct UrdfElements<'a> {
    /// The root's start tag, `<robot ...>` as written (with its name, version and
    /// namespaces), to wrap each batch in.
    root_tag: String,
    /// `<link>` and `<joint>` elements in document order, links without their
    /// `<visual>` and `<collision>` children (never used here, often most of a file).
    links_and_joints: Vec<Cow<'a, str>>,
    /// `<transmission>` elements.
    pub transmissions: Vec<&'a str>,
}

impl<'a> UrdfElements<'a> {
    pub fn split(text: &'a str) -> Result<Self, ModelError> {
        if text.len() as u64 > MAX_URDF_BYTES {
            return Err(ModelError::UrdfTooLarge { bytes: text.len() });
        }
        let malformed = |e: xmlparser::Error| ModelError::Malformed(e.to_string());
        // The open elements' names, root first.
        let mut open: Vec<&str> = Vec::new();
        let mut root_tag = None;
        let mut root_start = 0;
        let mut element_start = 0;
        let mut element_name = "";
        // Inside a link: where the text kept so far ends, the kept pieces, and where the
        // geometry child being skipped starts.
        let mut kept_from = 0;
        let mut pieces: Vec<&str> = Vec::new();
        let mut geometry_start = None;
        let mut links_and_joints = Vec::new();
        let mut transmissions = Vec::new();
        for token in xmlparser::Tokenizer::from(text) {
            match token.map_err(malformed)? {
                xmlparser::Token::ElementStart { local, span, .. } => {
                    let depth = open.len();
                    if depth == 0 {
                        if root_tag.is_some() {
                            return Err(ModelError::Malformed(
                                "the document has more than one root element".into(),
                            ));
                        }
                        if local.as_str() != "robot" {
                            return Err(ModelError::Malformed(format!(
                                "the root element is <{}>; a URDF's root element is <robot>",
                                local.as_str()
                            )));
                        }
                        root_start = span.start();
                    } else if depth == 1 {
                        element_start = span.start();
                        element_name = local.as_str();
                        kept_from = element_start;
                        pieces.clear();
                    } else if depth == 2
                        && element_name == "link"
                        && matches!(local.as_str(), "visual" | "collision")
                    {
                        pieces.push(&text[kept_from..span.start()]);
                        geometry_start = Some(span.start());
                    }
                    open.push(local.as_str());
                }
                // Before any copy of the root tag: a huge name costs its reading only.
                xmlparser::Token::Attribute { local, value, .. }
                    if matches!(local.as_str(), "name" | "link") =>
                {
                    let element = open.last().copied().unwrap_or("robot");
                    check_name(&format!("<{element}> {}", local.as_str()), value.as_str())?;
                }
                xmlparser::Token::ElementEnd { end, span } => {
                    let closes = !matches!(end, xmlparser::ElementEnd::Open);
                    if open.len() == 1 && root_tag.is_none() {
                        // The end of the root's start tag (`>` or `/>`).
                        let tag = &text[root_start..span.end()];
                        root_tag = Some(tag.trim_end_matches("/>").trim_end_matches('>').to_owned() + ">");
                    }
                    if closes {
                        open.pop();
                        if open.len() == 2 && geometry_start.take().is_some() {
                            kept_from = span.end();
                        }
                        if open.len() == 1 {
                            let element = &text[element_start..span.end()];
                            match element_name {
                                "link" if !pieces.is_empty() => {
                                    pieces.push(&text[kept_from..span.end()]);
                                    links_and_joints.push(Cow::Owned(pieces.concat()));
                                }
                                "link" | "joint" => links_and_joints.push(Cow::Borrowed(element)),
                                "transmission" => transmissions.push(element),
                                _ => {}
                            }
                        }
                    }
                }
                _ => {}
            }
        }
        if let Some(unclosed) = open.last() {
            return Err(ModelError::Malformed(format!(
                "the document ends inside <{unclosed}>: an element is not closed"
            )));
        }
        let root_tag =
            root_tag.ok_or_else(|| ModelError::Malformed("the document has no <robot> element".into()))?;
        Ok(UrdfElements {
            root_tag,
            links_and_joints,
            transmissions,
        })
    }

    /// The links and joints as urdf-rs reads them, a batch at a time.
    pub fn read(&self) -> Result<urdf_rs::Robot, ModelError> {
        let malformed = |e: urdf_rs::UrdfError| ModelError::Malformed(e.to_string());
        let mut robot = urdf_rs::read_from_string(&self.wrap(&[] as &[&str])).map_err(malformed)?;
        for batch in self.links_and_joints.chunks(BATCH) {
            let part = urdf_rs::read_from_string(&self.wrap(batch)).map_err(malformed)?;
            robot.links.extend(part.links);
            robot.joints.extend(part.joints);
        }
        Ok(robot)
    }

    /// `elements` inside the root's start tag, as a document of their own.
    pub fn wrap(&self, elements: &[impl AsRef<str>]) -> String {
        let length: usize = elements.iter().map(|e| e.as_ref().len()).sum();
        let mut document = String::with_capacity(self.root_tag.len() + length + 8);
        document.push_str(&self.root_tag);
        for element in elements {
            document.push_str(element.as_ref());
        }
        document.push_str("</robot>");
        document
    }
}
