//! Which of the context's sentences speaks of which obstacle, for obstacles the robot knows only by
//! their outline or place: "The round obstacle is a wine glass." is about the round obstacle next to
//! one goal, not the square one next to the other.
//!
//! A small model asked whether a mission speaks of "the round obstacle, or of the goal next to it"
//! has to join the context's sentence that says what the round obstacle is with the question, and
//! mostly does not; asked to write down what the round obstacle is, it names the one thing the context
//! speaks of for every obstacle. What it does well is tell how much two texts resemble each other. So
//! each sentence of the context is asked about each obstacle without a label ("Is the sentence about
//! this obstacle, or about the goal next to it?"), and about a blank obstacle; a sentence whose yes
//! log-odds are highest for one obstacle, above every other obstacle's and the blank's, is that
//! obstacle's, and is said again right after the sentence that introduces it. The questions then ask
//! about an obstacle whose own words are next to it.
//!
//! It is a wording option of the relevance reasoner ([`crate::relevance::RelevanceWording`]), off by
//! default: on the concept benchmark's development half it chose no better than the questions without
//! it, and took longer (`docs/reasoning.md`).

use minijinja::context;

use crate::objects::{Questions, Subject, SubjectKind};
use crate::prompt::PromptError;
use crate::reasoner::AskPolicy;
use crate::yesno::{ask_in_batches, render, FirstTokenScorer};

/// The attribution question's template: the sentence, the obstacle, the question.
const TEMPLATE: &str = "Sentence: {{ sentence }}\n{{ subject }}\n{{ question }}";

/// The question.
pub const QUESTION: &str = "Is the sentence about this obstacle, or about the goal next to it?";

/// The context's sentences: split after `.`, `!` or `?` followed by white space.
fn sentences(context: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut start = 0;
    let bytes = context.as_bytes();
    for (i, c) in context.char_indices() {
        let ends = matches!(c, '.' | '!' | '?') && bytes.get(i + 1).is_none_or(|b| b.is_ascii_whitespace());
        if ends {
            out.push(context[start..=i].trim());
            start = i + 1;
        }
    }
    out.push(context[start..].trim());
    out.retain(|s| !s.is_empty());
    out
}

/// Give each obstacle of `things` that has no label the sentences of `context` that are its
/// (see the module's docs), appended to its introducing sentence; `blank` is the obstacle with no
/// words of its own. With fewer than two such obstacles there is nothing to tell apart, and nothing
/// is asked (a scene whose other things are labelled: the context speaks of those). A failed call
/// leaves every obstacle as it was; the questions and calls are returned for the record.
pub(crate) async fn attribute(
    scorer: &dyn FirstTokenScorer,
    policy: &AskPolicy,
    context: &str,
    blank: &Subject,
    things: &mut [Subject],
) -> Result<Questions, PromptError> {
    let mut done = Questions::default();
    let described: Vec<usize> = (0..things.len())
        .filter(|&k| things[k].kind == SubjectKind::Obstacle && !things[k].labelled)
        .collect();
    let units = sentences(context);
    if described.len() < 2 || units.is_empty() {
        return Ok(done);
    }
    // For each sentence, each described obstacle and then the blank.
    let mut labels = Vec::new();
    for unit in &units {
        for subject in described.iter().map(|&k| &things[k]).chain([blank]) {
            done.prompts.push(render(
                TEMPLATE,
                context! { sentence => unit, subject => subject.sentence, question => QUESTION },
            )?);
            labels.push(format!("sentence \"{unit}\" is about {}", subject.name));
        }
    }
    let Some(odds) = ask_in_batches(
        scorer,
        policy,
        &labels,
        &done.prompts,
        &mut done.attempts,
        &mut done.model,
    )
    .await
    else {
        return Ok(done);
    };
    let width = described.len() + 1;
    let mut said: Vec<Vec<&str>> = vec![Vec::new(); described.len()];
    for (unit, row) in units.iter().zip(odds.chunks(width)) {
        if let Some(owner) = owner(row) {
            said[owner].push(unit);
        }
    }
    for (&k, own) in described.iter().zip(said) {
        if !own.is_empty() {
            let t = &mut things[k];
            t.sentence = format!("{} {}", t.sentence, own.join(" "));
        }
    }
    Ok(done)
}

/// Which obstacle a sentence is about, from its yes log-odds for each obstacle and, last, the
/// blank's: the one above all the others and the blank, if one is.
fn owner(row: &[f64]) -> Option<usize> {
    let (blank, obstacles) = row.split_last()?;
    let (best, top) = obstacles.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1))?;
    let beaten = obstacles.iter().enumerate().all(|(k, o)| k == best || o < top);
    (beaten && top > blank).then_some(best)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_context_splits_into_sentences() {
        assert_eq!(
            sentences("The round obstacle is a wine glass. Its stem snaps!  Careful? 3.5 cm.\n"),
            [
                "The round obstacle is a wine glass.",
                "Its stem snaps!",
                "Careful?",
                "3.5 cm."
            ]
        );
        assert_eq!(sentences("no full stop"), ["no full stop"]);
        assert!(sentences("  ").is_empty());
    }

    #[test]
    fn a_sentence_is_the_obstacles_it_is_most_about_if_that_beats_the_blank() {
        assert_eq!(owner(&[-0.05, 0.19, 0.1]), Some(1));
        assert_eq!(owner(&[0.33, 0.2, 0.35]), None, "the blank is as likely");
        assert_eq!(owner(&[0.3, 0.3, 0.1]), None, "a tie is no one's");
        assert_eq!(owner(&[0.4, 0.1]), Some(0), "one obstacle against the blank");
        assert_eq!(owner(&[0.1]), None);
    }
}
