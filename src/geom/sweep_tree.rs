//! The ordered status structure of the plane sweeps (simplicity test, monotone partition).
//!
//! A treap over arena nodes with parent links. Unlike `BTreeMap` it takes its order from a
//! closure at each call, because the order of segments along a sweep line exists only while
//! they are all active, and because comparing may itself discover an intersection, which the
//! closure reports as an error that aborts the operation. Priorities come from a fixed-seed
//! generator: the expected depth is O(log n) whatever the input, and runs are reproducible.

const NIL: u32 = u32::MAX;

#[derive(Clone, Copy, Debug)]
struct Node {
    item: u32,
    left: u32,
    right: u32,
    parent: u32,
    prio: u32,
}

/// A handle to an element of a [`SweepTree`], valid until that element is removed.
pub type Handle = u32;

#[derive(Clone, Debug)]
pub struct SweepTree {
    nodes: Vec<Node>,
    root: u32,
    free: Vec<u32>,
    rng: u64,
    len: usize,
}

impl Default for SweepTree {
    fn default() -> Self {
        SweepTree::new()
    }
}

impl SweepTree {
    pub fn new() -> SweepTree {
        SweepTree::with_capacity(0)
    }

    pub fn with_capacity(n: usize) -> SweepTree {
        SweepTree {
            nodes: Vec::with_capacity(n),
            root: NIL,
            free: Vec::new(),
            rng: 0x853c_49e6_748f_ea9b,
            len: 0,
        }
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    fn next_prio(&mut self) -> u32 {
        // splitmix64
        self.rng = self.rng.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.rng;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        (z ^ (z >> 31)) as u32
    }

    /// The item stored at `h`.
    pub fn item(&self, h: Handle) -> u32 {
        self.nodes[h as usize].item
    }

    /// Replace the item at `h` by one that takes its place in the order (a polygon edge
    /// continuing the one that ends at the current event).
    pub fn replace(&mut self, h: Handle, item: u32) {
        self.nodes[h as usize].item = item;
    }

    /// Insert `item` immediately after (`after = true`) or before the element at `h`, with
    /// no comparisons: for two edges that start at the same vertex, nothing lies between.
    pub fn insert_next_to(&mut self, h: Handle, item: u32, after: bool) -> Handle {
        // The new node becomes the right child of h, or the extreme node of h's right subtree
        // gets it as a left child (mirrored for `before`).
        let (mut parent, mut left) = (h, !after);
        let child = if after {
            self.nodes[h as usize].right
        } else {
            self.nodes[h as usize].left
        };
        if child != NIL {
            let mut c = child;
            loop {
                let next = if after {
                    self.nodes[c as usize].left
                } else {
                    self.nodes[c as usize].right
                };
                if next == NIL {
                    break;
                }
                c = next;
            }
            parent = c;
            left = after;
        }
        self.attach(parent, left, item)
    }

    /// Insert `item`. `goes_before(existing)` says whether the new item is ordered before
    /// `existing`; an error from it aborts the insertion (the tree is left unchanged).
    pub fn insert_by<E>(
        &mut self,
        item: u32,
        mut goes_before: impl FnMut(u32) -> Result<bool, E>,
    ) -> Result<Handle, E> {
        let mut parent = NIL;
        let mut cur = self.root;
        let mut left = false;
        while cur != NIL {
            parent = cur;
            left = goes_before(self.nodes[cur as usize].item)?;
            cur = if left {
                self.nodes[cur as usize].left
            } else {
                self.nodes[cur as usize].right
            };
        }
        Ok(self.attach(parent, left, item))
    }

    /// Attach a new leaf holding `item` under `parent` (NIL: as the root), then restore the
    /// heap order on priorities.
    fn attach(&mut self, parent: u32, left: bool, item: u32) -> Handle {
        let prio = self.next_prio();
        let node = Node {
            item,
            left: NIL,
            right: NIL,
            parent,
            prio,
        };
        let h = match self.free.pop() {
            Some(h) => {
                self.nodes[h as usize] = node;
                h
            }
            None => {
                self.nodes.push(node);
                (self.nodes.len() - 1) as u32
            }
        };
        if parent == NIL {
            self.root = h;
        } else if left {
            self.nodes[parent as usize].left = h;
        } else {
            self.nodes[parent as usize].right = h;
        }
        while self.nodes[h as usize].parent != NIL
            && self.nodes[self.nodes[h as usize].parent as usize].prio < prio
        {
            self.rotate_up(h);
        }
        self.len += 1;
        h
    }

    /// Rotate `x` above its parent.
    fn rotate_up(&mut self, x: u32) {
        let p = self.nodes[x as usize].parent;
        let g = self.nodes[p as usize].parent;
        if self.nodes[p as usize].left == x {
            let b = self.nodes[x as usize].right;
            self.nodes[p as usize].left = b;
            if b != NIL {
                self.nodes[b as usize].parent = p;
            }
            self.nodes[x as usize].right = p;
        } else {
            let b = self.nodes[x as usize].left;
            self.nodes[p as usize].right = b;
            if b != NIL {
                self.nodes[b as usize].parent = p;
            }
            self.nodes[x as usize].left = p;
        }
        self.nodes[p as usize].parent = x;
        self.nodes[x as usize].parent = g;
        if g == NIL {
            self.root = x;
        } else if self.nodes[g as usize].left == p {
            self.nodes[g as usize].left = x;
        } else {
            self.nodes[g as usize].right = x;
        }
    }

    /// Remove the element at `h`.
    pub fn remove(&mut self, h: Handle) {
        loop {
            let n = self.nodes[h as usize];
            let c = match (n.left, n.right) {
                (NIL, NIL) => break,
                (l, NIL) => l,
                (NIL, r) => r,
                (l, r) => {
                    if self.nodes[l as usize].prio > self.nodes[r as usize].prio {
                        l
                    } else {
                        r
                    }
                }
            };
            self.rotate_up(c);
        }
        let p = self.nodes[h as usize].parent;
        if p == NIL {
            self.root = NIL;
        } else if self.nodes[p as usize].left == h {
            self.nodes[p as usize].left = NIL;
        } else {
            self.nodes[p as usize].right = NIL;
        }
        self.free.push(h);
        self.len -= 1;
    }

    /// The element just before `h` in the order.
    pub fn prev(&self, h: Handle) -> Option<Handle> {
        let n = &self.nodes[h as usize];
        if n.left != NIL {
            let mut c = n.left;
            while self.nodes[c as usize].right != NIL {
                c = self.nodes[c as usize].right;
            }
            return Some(c);
        }
        let mut c = h;
        let mut p = n.parent;
        while p != NIL && self.nodes[p as usize].left == c {
            c = p;
            p = self.nodes[p as usize].parent;
        }
        (p != NIL).then_some(p)
    }

    /// The element just after `h` in the order.
    pub fn next(&self, h: Handle) -> Option<Handle> {
        let n = &self.nodes[h as usize];
        if n.right != NIL {
            let mut c = n.right;
            while self.nodes[c as usize].left != NIL {
                c = self.nodes[c as usize].left;
            }
            return Some(c);
        }
        let mut c = h;
        let mut p = n.parent;
        while p != NIL && self.nodes[p as usize].right == c {
            c = p;
            p = self.nodes[p as usize].parent;
        }
        (p != NIL).then_some(p)
    }

    /// The last element for which `pred` holds, where `pred` holds on a prefix of the order.
    pub fn find_last<E>(
        &self,
        mut pred: impl FnMut(u32) -> Result<bool, E>,
    ) -> Result<Option<Handle>, E> {
        let mut best = None;
        let mut cur = self.root;
        while cur != NIL {
            if pred(self.nodes[cur as usize].item)? {
                best = Some(cur);
                cur = self.nodes[cur as usize].right;
            } else {
                cur = self.nodes[cur as usize].left;
            }
        }
        Ok(best)
    }

    /// Items in order (for tests and sanity checks).
    pub fn items(&self) -> Vec<u32> {
        let mut out = Vec::with_capacity(self.len);
        let mut cur = self.root;
        if cur == NIL {
            return out;
        }
        while self.nodes[cur as usize].left != NIL {
            cur = self.nodes[cur as usize].left;
        }
        let mut h = Some(cur);
        while let Some(x) = h {
            out.push(self.nodes[x as usize].item);
            h = self.next(x);
        }
        out
    }

    /// Check the treap invariants (heap order on priorities, parent links). For tests.
    pub fn sanity_check(&self) -> bool {
        let mut count = 0;
        let mut stack = vec![(self.root, NIL)];
        while let Some((c, p)) = stack.pop() {
            if c == NIL {
                continue;
            }
            count += 1;
            let n = &self.nodes[c as usize];
            if n.parent != p {
                return false;
            }
            if p != NIL && self.nodes[p as usize].prio < n.prio {
                return false;
            }
            stack.push((n.left, c));
            stack.push((n.right, c));
        }
        count == self.len
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn behaves_like_a_sorted_vec() {
        let mut t = SweepTree::new();
        let mut model: Vec<u32> = Vec::new();
        let mut handles = std::collections::HashMap::new();
        let mut s = 7u64;
        for step in 0..20000u32 {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let r = (s >> 33) as u32;
            if model.is_empty() || !r.is_multiple_of(3) {
                let key = r % 100_000;
                if model.binary_search(&key).is_ok() {
                    continue;
                }
                let h = t.insert_by(key, |e| Ok::<bool, ()>(key < e)).unwrap();
                handles.insert(key, h);
                let pos = model.binary_search(&key).unwrap_err();
                model.insert(pos, key);
                let prev = t.prev(h).map(|x| t.item(x));
                let next = t.next(h).map(|x| t.item(x));
                assert_eq!(prev, pos.checked_sub(1).map(|p| model[p]));
                assert_eq!(next, model.get(pos + 1).copied());
            } else {
                let key = model.remove((r as usize / 3) % model.len());
                let h = handles.remove(&key).unwrap();
                t.remove(h);
            }
            if step % 1000 == 0 {
                assert!(t.sanity_check());
                assert_eq!(t.items(), model);
                let probe = r % 100_000;
                let want = model.iter().rev().find(|&&k| k <= probe).copied();
                let got = t
                    .find_last(|e| Ok::<bool, ()>(e <= probe))
                    .unwrap()
                    .map(|h| t.item(h));
                assert_eq!(got, want);
            }
        }
        assert_eq!(t.len(), model.len());
    }

    #[test]
    fn insert_next_to_places_items_adjacently() {
        let mut t = SweepTree::new();
        let mut model = vec![];
        let mut handles = vec![];
        let h = t.insert_by(1000, |_| Ok::<bool, ()>(true)).unwrap();
        model.push(1000u32);
        handles.push(h);
        let mut s = 3u64;
        for i in 0..3000u32 {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let k = (s >> 33) as usize % handles.len();
            let after = s >> 63 == 1;
            let h = t.insert_next_to(handles[k], i, after);
            let pos = model.iter().position(|&x| x == t.item(handles[k])).unwrap();
            model.insert(if after { pos + 1 } else { pos }, i);
            handles.push(h);
        }
        assert!(t.sanity_check());
        assert_eq!(t.items(), model);
    }

    #[test]
    fn comparator_errors_abort_cleanly() {
        let mut t = SweepTree::new();
        for k in [5u32, 3, 8] {
            t.insert_by(k, |e| Ok::<bool, ()>(k < e)).unwrap();
        }
        assert!(t
            .insert_by(4, |e| if e == 3 { Err("boom") } else { Ok(4 < e) })
            .is_err());
        assert_eq!(t.items(), vec![3, 5, 8]);
        assert!(t.sanity_check());
    }
}
