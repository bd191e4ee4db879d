//! Fallible allocation for every buffer whose size a caller controls (textures,
//! framebuffers, pixel rectangles, vertex arrays): Rust's `vec![x; n]` aborts the
//! process when the allocator says no, and a GL must record GL_OUT_OF_MEMORY instead
//! and leave its state as it was (GL 1.5 §2.5). Callers allocate everything a command
//! needs before they change any state.

/// The allocator could not give the memory asked for (GL_OUT_OF_MEMORY as a
/// `state::GlError`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OutOfMemory;

/// `vec![value; len]`, or [`OutOfMemory`].
pub fn filled<T: Clone>(len: usize, value: T) -> Result<Vec<T>, OutOfMemory> {
    let mut v = Vec::new();
    v.try_reserve_exact(len).map_err(|_| OutOfMemory)?;
    v.resize(len, value);
    Ok(v)
}

/// An empty vector with room for `len` items, or [`OutOfMemory`].
pub fn with_capacity<T>(len: usize) -> Result<Vec<T>, OutOfMemory> {
    let mut v = Vec::new();
    v.try_reserve_exact(len).map_err(|_| OutOfMemory)?;
    Ok(v)
}

/// Makes room in `v` for `additional` more items, or [`OutOfMemory`] (then `v` is
/// unchanged).
pub fn reserve<T>(v: &mut Vec<T>, additional: usize) -> Result<(), OutOfMemory> {
    v.try_reserve(additional).map_err(|_| OutOfMemory)
}

/// Makes room in `map` for `additional` more entries, or [`OutOfMemory`].
pub fn reserve_map<K: Eq + std::hash::Hash, V>(
    map: &mut std::collections::HashMap<K, V>,
    additional: usize,
) -> Result<(), OutOfMemory> {
    map.try_reserve(additional).map_err(|_| OutOfMemory)
}

/// A copy of `items`, or [`OutOfMemory`].
pub fn copied<T: Clone>(items: &[T]) -> Result<Vec<T>, OutOfMemory> {
    let mut v = with_capacity(items.len())?;
    v.extend_from_slice(items);
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn impossible_sizes_fail_instead_of_aborting() {
        assert_eq!(filled(usize::MAX / 2, 0u8), Err(OutOfMemory));
        assert_eq!(
            with_capacity::<[u8; 4]>(usize::MAX / 4).err(),
            Some(OutOfMemory)
        );
        let mut v = vec![1u32, 2];
        assert_eq!(reserve(&mut v, usize::MAX / 8), Err(OutOfMemory));
        assert_eq!(v, [1, 2]);
        assert_eq!(filled(3, 7u16), Ok(vec![7, 7, 7]));
        assert_eq!(copied(&[1, 2, 3]), Ok(vec![1, 2, 3]));
    }
}
