//! Test support: the layout naga gives a WGSL struct, so that each `#[repr(C)]` GPU struct is held
//! against its declaration (size and every member's offset), as `re_renderer` checks its padded
//! structs.

use naga::TypeInner;

/// Asserts that the struct `name` declared in `source` has span `size` and exactly the members
/// `fields` (WGSL name, Rust offset), in order.
pub fn assert_matches_wgsl(source: &str, name: &str, size: usize, fields: &[(&str, usize)]) {
    let module = naga::front::wgsl::parse_str(source)
        .unwrap_or_else(|e| panic!("{}", e.emit_to_string(source)));
    let (members, span) = module
        .types
        .iter()
        .find_map(|(_, ty)| match &ty.inner {
            TypeInner::Struct { members, span } if ty.name.as_deref() == Some(name) => {
                Some((members, *span))
            }
            _ => None,
        })
        .unwrap_or_else(|| panic!("no struct {name} in the WGSL"));
    let wgsl: Vec<(&str, usize)> = members
        .iter()
        .map(|m| (m.name.as_deref().unwrap_or("?"), m.offset as usize))
        .collect();
    assert_eq!(wgsl, fields, "{name}: members and offsets, WGSL vs Rust");
    assert_eq!(span as usize, size, "{name}: size, WGSL vs Rust");
}
