//! What a URDF's XML must satisfy before urdf-rs reads it: urdf-rs parses
//! the text with RustyXML and writes it out again (to sort links before
//! joints), and two documents that parse take that writer down. Elements
//! nested past [`MAX_URDF_DEPTH`] overflow the stack of its recursive
//! writer (and of a tree's drop); a name in a namespace without a declared
//! prefix (`:joint="1"` beside `xmlns="..."`) panics in it. Both are
//! refused here, with a message, before urdf-rs sees the text.

use std::collections::HashSet;

/// The deepest nesting of elements a URDF may have: a URDF needs about
/// six (robot, link, visual, geometry, mesh); the bound leaves room for
/// tool-specific extensions and keeps the recursive readers' stacks small.
pub const MAX_URDF_DEPTH: usize = 100;

/// The namespaces RustyXML binds to a prefix in every document.
const XML_NS: &str = "http://www.w3.org/XML/1998/namespace";
const XMLNS_NS: &str = "http://www.w3.org/2000/xmlns/";

/// Refuses a text whose elements nest past [`MAX_URDF_DEPTH`] or whose
/// parsed names use a namespace with no prefix in scope.
pub(super) fn check(text: &str) -> Result<(), String> {
    let depth = nesting_depth(text.as_bytes());
    if depth > MAX_URDF_DEPTH {
        return Err(format!(
            "not a valid URDF: elements nest {depth} deep, past the bound of {MAX_URDF_DEPTH}"
        ));
    }
    // A document RustyXML does not parse is left to urdf-rs, which says why.
    match text.parse::<xml::Element>() {
        Ok(root) => namespaces_have_prefixes(&root),
        Err(_) => Ok(()),
    }
}

/// The deepest element nesting of an XML text (an upper bound where the
/// text is not well-formed), from a scan that skips comments, CDATA,
/// processing instructions, declarations and quoted attribute values.
fn nesting_depth(b: &[u8]) -> usize {
    let (mut depth, mut deepest, mut i) = (0usize, 0usize, 0usize);
    let skip_to = |from: usize, end: &[u8]| -> usize {
        b[from..]
            .windows(end.len())
            .position(|w| w == end)
            .map_or(b.len(), |p| from + p + end.len())
    };
    while i < b.len() {
        if b[i] != b'<' {
            i += 1;
            continue;
        }
        let rest = &b[i..];
        if rest.starts_with(b"<!--") {
            i = skip_to(i + 4, b"-->");
        } else if rest.starts_with(b"<![CDATA[") {
            i = skip_to(i + 9, b"]]>");
        } else if rest.starts_with(b"<?") {
            i = skip_to(i + 2, b"?>");
        } else if rest.starts_with(b"<!") {
            i = skip_to(i + 2, b">");
        } else if rest.starts_with(b"</") {
            depth = depth.saturating_sub(1);
            i = skip_to(i + 2, b">");
        } else {
            // A start tag: to its '>', over quoted values; "/>" closes it.
            let mut j = i + 1;
            let mut quote = None;
            while j < b.len() {
                match (quote, b[j]) {
                    (None, q @ (b'"' | b'\'')) => quote = Some(q),
                    (Some(q), c) if c == q => quote = None,
                    (None, b'>') => break,
                    _ => {}
                }
                j += 1;
            }
            let self_closing = j < b.len() && j > i + 1 && b[j - 1] == b'/';
            if !self_closing {
                depth += 1;
                deepest = deepest.max(depth);
            }
            i = j + 1;
        }
    }
    deepest
}

/// Every element's and attribute's namespace has a prefix declared on it
/// or an ancestor (or is the element's default namespace), as RustyXML's
/// writer requires. The walk is iterative; the depth is already bounded.
fn namespaces_have_prefixes(root: &xml::Element) -> Result<(), String> {
    let mut stack: Vec<(&xml::Element, HashSet<&str>, Option<&str>)> =
        vec![(root, HashSet::from([XML_NS, XMLNS_NS]), None)];
    while let Some((e, mut bound, mut default_ns)) = stack.pop() {
        for ((name, ns), value) in &e.attributes {
            match ns.as_deref() {
                None if name == "xmlns" => {
                    default_ns = (!value.is_empty()).then_some(value.as_str());
                }
                Some(XMLNS_NS) => {
                    bound.insert(value.as_str());
                }
                _ => {}
            }
        }
        let unbound = |ns: &str| !bound.contains(ns);
        if e.ns.as_deref() != default_ns && e.ns.as_deref().is_none_or(unbound) {
            return Err(format!(
                "not a valid URDF: element <{}> is in a namespace ({}) with no prefix declared",
                e.name,
                e.ns.as_deref().unwrap_or("none")
            ));
        }
        for (name, ns) in e.attributes.keys() {
            if let Some(ns) = ns.as_deref().filter(|ns| unbound(ns)) {
                return Err(format!(
                    "not a valid URDF: attribute {name} of <{}> is in a namespace ({ns}) with no \
                     prefix declared",
                    e.name
                ));
            }
        }
        for child in e.children.iter().filter_map(|c| match c {
            xml::Xml::ElementNode(c) => Some(c),
            _ => None,
        }) {
            stack.push((child, bound.clone(), default_ns));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_counts_open_elements_not_closed_comments_or_values() {
        assert_eq!(nesting_depth(b"<a><b/><c><d></d></c></a>"), 3);
        assert_eq!(
            nesting_depth(b"<?xml version='1.0'?><a x='<b>'><!-- <c><d> --></a>"),
            1
        );
        assert_eq!(nesting_depth(b"<a><![CDATA[<b><c>]]></a>"), 1);
        assert_eq!(nesting_depth(b"<a>".repeat(5).as_slice()), 5);
    }

    #[test]
    fn a_declared_namespace_passes_and_an_undeclared_one_is_named() {
        let ok = r#"<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro"><xacro:property name="p"/><link name="a"/></robot>"#;
        assert_eq!(check(ok), Ok(()));
        let default = r#"<robot name="r" xmlns="urn:x"><link name="a"/></robot>"#;
        assert_eq!(check(default), Ok(()));
        let bad = r#"<robot name="r"><link name="a"><inertial :m="1" xmlns="u"/></link></robot>"#;
        let e = check(bad).unwrap_err();
        assert!(e.contains("attribute m of <inertial>"), "{e}");
    }

    #[test]
    fn nesting_past_the_bound_is_refused_before_parsing() {
        let deep = format!("<robot name=\"r\">{}", "<a>".repeat(1_000_000));
        let e = check(&deep).unwrap_err();
        assert!(e.contains("past the bound of 100"), "{e}");
    }
}
