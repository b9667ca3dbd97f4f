//! Connected blocks of variables: the columns that appear in a set of pairs `(i, j)` (the
//! quadratic terms `x_i·x_j` of an objective), split into the connected components of the graph
//! with those pairs as edges. A sum of squares of a few variables each falls apart into small
//! blocks, so dense work per block (a factorisation) stays cheap.

use indexmap::IndexMap;

/// The blocks of a set of column pairs (see the module docs).
pub(crate) struct Blocks {
    /// The distinct columns, in order of first appearance; a column's position here is its
    /// *local* index.
    pub columns: Vec<usize>,
    /// Local index of each column.
    pub local: IndexMap<usize, usize>,
    /// Each block's members as local indices, ascending; blocks ordered by their first member.
    pub blocks: Vec<Vec<usize>>,
    /// The block of each local index.
    pub block_of: Vec<usize>,
}

fn find(parent: &mut [usize], mut i: usize) -> usize {
    while parent[i] != i {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    i
}

/// The connected blocks of the graph with edges `pairs` (union-find with path halving).
pub(crate) fn connected_blocks(pairs: &[(usize, usize)]) -> Blocks {
    let mut local: IndexMap<usize, usize> = IndexMap::new();
    for &(a, b) in pairs {
        for v in [a, b] {
            let n = local.len();
            local.entry(v).or_insert(n);
        }
    }
    let mut parent: Vec<usize> = (0..local.len()).collect();
    for &(a, b) in pairs {
        let (ra, rb) = (find(&mut parent, local[&a]), find(&mut parent, local[&b]));
        if ra != rb {
            parent[ra] = rb;
        }
    }
    let mut by_root: IndexMap<usize, Vec<usize>> = IndexMap::new();
    for i in 0..local.len() {
        let r = find(&mut parent, i);
        by_root.entry(r).or_default().push(i);
    }
    let blocks: Vec<Vec<usize>> = by_root.into_values().collect();
    let mut block_of = vec![0; local.len()];
    for (b, members) in blocks.iter().enumerate() {
        for &i in members {
            block_of[i] = b;
        }
    }
    Blocks {
        columns: local.keys().copied().collect(),
        local,
        blocks,
        block_of,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pairs_fall_apart_into_components() {
        let b = connected_blocks(&[(4, 4), (7, 2), (2, 9), (4, 1)]);
        assert_eq!(b.columns, [4, 7, 2, 9, 1]);
        assert_eq!(b.blocks, [vec![0, 4], vec![1, 2, 3]]);
        assert_eq!(b.block_of, [0, 1, 1, 1, 0]);
    }
}
