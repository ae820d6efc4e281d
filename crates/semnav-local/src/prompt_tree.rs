//! Several prompts as one tree of tokens, for decoding them together: a token that prompts agree on up
//! to it is one node, decoded once and placed in the cache sequence of every prompt through it.

use std::collections::HashMap;
use std::hash::Hash;

/// One token of the tree.
#[derive(Debug, Clone, PartialEq)]
pub struct Node<T> {
    /// The token.
    pub token: T,
    /// Its position in each prompt through it, from 0.
    pub position: usize,
    /// The prompts through it (their indices, which are their cache sequences).
    pub sequences: Vec<i32>,
    /// Whether it is the last token of a prompt (its logits are wanted).
    pub last: bool,
}

/// The tokens of some prompts from position `from` on, each shared token once. A node comes after
/// the node before it in every prompt, so the nodes can be decoded in order.
#[derive(Debug, Clone, PartialEq)]
pub struct PromptTree<T> {
    /// The nodes, each after its predecessor.
    pub nodes: Vec<Node<T>>,
    /// Each prompt's last node (an index into `nodes`).
    pub last_nodes: Vec<usize>,
}

impl<T: Copy + Eq + Hash> PromptTree<T> {
    /// The tree of `prompts` from position `from` on (they must agree before it), or `None` if a
    /// prompt is no longer than `from`.
    pub fn new(prompts: &[Vec<T>], from: usize) -> Option<Self> {
        let mut nodes: Vec<Node<T>> = Vec::new();
        let mut children: HashMap<(Option<usize>, T), usize> = HashMap::new();
        let mut last_nodes = Vec::with_capacity(prompts.len());
        for (sequence, prompt) in prompts.iter().enumerate() {
            let mut parent = None;
            for (position, &token) in prompt.iter().enumerate().skip(from) {
                let node = *children.entry((parent, token)).or_insert_with(|| {
                    nodes.push(Node {
                        token,
                        position,
                        sequences: Vec::new(),
                        last: false,
                    });
                    nodes.len() - 1
                });
                nodes[node].sequences.push(sequence as i32);
                parent = Some(node);
            }
            let last = parent?;
            nodes[last].last = true;
            last_nodes.push(last);
        }
        Some(PromptTree { nodes, last_nodes })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shared_tokens_are_one_node_in_every_sequence_through_it() {
        // From position 1: "b c d" and "b c e" share "b c"; "f" is on its own; the fourth repeats the
        // first.
        let prompts = vec![vec![0, 1, 2, 3], vec![0, 1, 2, 4], vec![0, 5], vec![0, 1, 2, 3]];
        let tree = PromptTree::new(&prompts, 1).unwrap();
        let nodes: Vec<(i32, usize, Vec<i32>, bool)> = tree
            .nodes
            .iter()
            .map(|n| (n.token, n.position, n.sequences.clone(), n.last))
            .collect();
        assert_eq!(
            nodes,
            [
                (1, 1, vec![0, 1, 3], false),
                (2, 2, vec![0, 1, 3], false),
                (3, 3, vec![0, 3], true),
                (4, 3, vec![1], true),
                (5, 1, vec![2], true),
            ]
        );
        assert_eq!(tree.last_nodes, [2, 3, 4, 2]);
    }

    #[test]
    fn a_prompt_inside_another_ends_on_an_inner_node() {
        let tree = PromptTree::new(&[vec![7, 8, 9], vec![7, 8]], 0).unwrap();
        assert_eq!(tree.last_nodes, [2, 1]);
        assert!(tree.nodes[1].last && tree.nodes[2].last && !tree.nodes[0].last);
        assert_eq!(tree.nodes[1].sequences, [0, 1]);
    }

    #[test]
    fn the_same_token_after_different_tokens_is_two_nodes() {
        let tree = PromptTree::new(&[vec![1, 3], vec![2, 3]], 0).unwrap();
        assert_eq!(tree.nodes.len(), 4);
        assert_eq!(tree.nodes[3].position, 1);
        assert_eq!(tree.nodes[3].sequences, [1]);
    }

    #[test]
    fn a_prompt_no_longer_than_the_start_has_no_tree() {
        assert_eq!(PromptTree::new(&[vec![1, 2], vec![1]], 1), None);
    }
}
