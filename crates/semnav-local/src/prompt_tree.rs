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
    /// Whether its logits are wanted (by some prompt through it).
    pub logits: bool,
}

/// The tokens of some prompts from position `from` on, each shared token once. A node comes after
/// the node before it in every prompt, so the nodes can be decoded in order.
#[derive(Debug, Clone, PartialEq)]
pub struct PromptTree<T> {
    /// The nodes, each after its predecessor.
    pub nodes: Vec<Node<T>>,
}

impl<T: Copy + Eq + Hash> PromptTree<T> {
    /// The tree of `prompts` from position `from` on (they must agree before it), with the logits of
    /// prompt `k`'s positions from `logits_from[k]` on wanted; `None` if a prompt is no longer than
    /// `from` or `logits_from` does not have one position per prompt.
    pub fn new<P: AsRef<[T]>>(prompts: &[P], from: usize, logits_from: &[usize]) -> Option<Self> {
        if logits_from.len() != prompts.len() {
            return None;
        }
        let mut nodes: Vec<Node<T>> = Vec::new();
        let mut children: HashMap<(Option<usize>, T), usize> = HashMap::new();
        for (sequence, (prompt, &wanted)) in prompts.iter().zip(logits_from).enumerate() {
            let mut parent = None;
            for (position, &token) in prompt.as_ref().iter().enumerate().skip(from) {
                let node = *children.entry((parent, token)).or_insert_with(|| {
                    nodes.push(Node {
                        token,
                        position,
                        sequences: Vec::new(),
                        logits: false,
                    });
                    nodes.len() - 1
                });
                nodes[node].sequences.push(sequence as i32);
                nodes[node].logits |= position >= wanted;
                parent = Some(node);
            }
            // A prompt no longer than `from` has no node: no tree.
            parent?;
        }
        Some(PromptTree { nodes })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tree with each prompt's last token's logits wanted (its answer's first token).
    fn of_last_tokens(prompts: &[Vec<i32>], from: usize) -> Option<PromptTree<i32>> {
        let ends: Vec<usize> = prompts.iter().map(|p| p.len().saturating_sub(1)).collect();
        PromptTree::new(prompts, from, &ends)
    }

    #[test]
    fn shared_tokens_are_one_node_in_every_sequence_through_it() {
        // From position 1: "b c d" and "b c e" share "b c"; "f" is on its own; the fourth repeats the
        // first.
        let prompts = vec![vec![0, 1, 2, 3], vec![0, 1, 2, 4], vec![0, 5], vec![0, 1, 2, 3]];
        let tree = of_last_tokens(&prompts, 1).unwrap();
        let nodes: Vec<(i32, usize, Vec<i32>, bool)> = tree
            .nodes
            .iter()
            .map(|n| (n.token, n.position, n.sequences.clone(), n.logits))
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
    }

    #[test]
    fn a_prompt_inside_another_ends_on_an_inner_node() {
        let tree = of_last_tokens(&[vec![7, 8, 9], vec![7, 8]], 0).unwrap();
        assert_eq!(tree.nodes.len(), 3);
        assert!(tree.nodes[1].logits && tree.nodes[2].logits && !tree.nodes[0].logits);
        assert_eq!(tree.nodes[1].sequences, [0, 1]);
    }

    #[test]
    fn the_same_token_after_different_tokens_is_two_nodes() {
        let tree = of_last_tokens(&[vec![1, 3], vec![2, 3]], 0).unwrap();
        assert_eq!(tree.nodes.len(), 4);
        assert_eq!(tree.nodes[3].position, 1);
        assert_eq!(tree.nodes[3].sequences, [1]);
    }

    #[test]
    fn each_prompt_wants_logits_from_where_it_says() {
        // An answer's tokens after two prompts: the first wants every logit from position 2 on, the
        // second from 3 on; the shared node at 2 is wanted by the first.
        let tree = PromptTree::new(&[vec![5, 6, 7, 8], vec![5, 6, 7, 9, 1]], 1, &[2, 3]).unwrap();
        let nodes: Vec<(i32, usize, bool)> = tree
            .nodes
            .iter()
            .map(|n| (n.token, n.position, n.logits))
            .collect();
        assert_eq!(
            nodes,
            [
                (6, 1, false),
                (7, 2, true),
                (8, 3, true),
                (9, 3, true),
                (1, 4, true)
            ]
        );
    }

    #[test]
    fn a_prompt_no_longer_than_the_start_has_no_tree() {
        assert_eq!(of_last_tokens(&[vec![1, 2], vec![1]], 1), None);
        assert_eq!(PromptTree::new(&[vec![1, 2]], 0, &[1, 1]), None);
    }
}
