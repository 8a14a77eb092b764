//! Node-wise gathering of element contributions: the elements write their nodal forces into
//! their own slots in parallel, then every node sums the slots that belong to it, in a fixed
//! order, also in parallel. No atomics and no colouring, and the sum is the same on any number
//! of threads.

/// For every node, the slots (indices into a flat array of per-slot vectors) that are its.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Incidence {
    ptr: Vec<u32>,
    slots: Vec<u32>,
}

impl Incidence {
    /// From the node of every slot (slot k belongs to node `node_of[k]`), over `n_nodes`.
    pub fn new(n_nodes: usize, node_of: impl Iterator<Item = u32> + Clone) -> Self {
        let mut count = vec![0u32; n_nodes + 1];
        for n in node_of.clone() {
            count[n as usize + 1] += 1;
        }
        for i in 0..n_nodes {
            count[i + 1] += count[i];
        }
        let mut fill = count.clone();
        let mut slots = vec![0u32; count[n_nodes] as usize];
        for (k, n) in node_of.enumerate() {
            let f = &mut fill[n as usize];
            slots[*f as usize] = k as u32;
            *f += 1;
        }
        Incidence { ptr: count, slots }
    }

    /// The sum over node `n`'s slots of `values`.
    #[inline]
    pub fn sum(&self, n: usize, values: &[[f64; 3]]) -> [f64; 3] {
        let mut s = [0.0; 3];
        for &k in &self.slots[self.ptr[n] as usize..self.ptr[n + 1] as usize] {
            let v = &values[k as usize];
            s[0] += v[0];
            s[1] += v[1];
            s[2] += v[2];
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn test_incidence_sums_each_nodes_slots() {
        // slots of nodes [2, 0, 2, 1, 0]
        let inc = Incidence::new(3, [2u32, 0, 2, 1, 0].into_iter());
        let v = [
            [1.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [4.0, 0.0, 0.0],
            [8.0, 0.0, 0.0],
            [16.0, 0.0, 0.0],
        ];
        assert_eq!(inc.sum(0, &v)[0], 18.0);
        assert_eq!(inc.sum(1, &v)[0], 8.0);
        assert_eq!(inc.sum(2, &v)[0], 5.0);
    }
}
