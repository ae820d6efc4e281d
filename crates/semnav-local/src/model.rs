//! The llama.cpp worker thread and the [`FirstTokenScorer`] in front of it.

use std::num::NonZeroU32;
use std::path::{Path, PathBuf};
use std::sync::mpsc;

use async_trait::async_trait;
use llama_cpp_2::context::params::LlamaContextParams;
use llama_cpp_2::context::LlamaContext;
use llama_cpp_2::llama_backend::LlamaBackend;
use llama_cpp_2::llama_batch::LlamaBatch;
use llama_cpp_2::model::params::LlamaModelParams;
use llama_cpp_2::model::{LlamaChatMessage, LlamaChatTemplate, LlamaModel};
use llama_cpp_2::sampling::LlamaSampler;
use llama_cpp_2::token::data::LlamaTokenData;
use llama_cpp_2::token::data_array::LlamaTokenDataArray;
use llama_cpp_2::token::LlamaToken;
use llama_cpp_2::{LlamaStateSeqFlags, SeqState};
use serde_json::Value;

use semnav_reason::grammar::gbnf;
use semnav_reason::likelihood::{AnswerScorer, Scores};
use semnav_reason::prompt::Prompt;
use semnav_reason::reasoner::{Backend, BackendError, Reply, TokenUsage};
use semnav_reason::yesno::{FirstTokenScorer, FirstTokens};

use crate::prompt_tree::{Node, PromptTree};

/// Tokens decoded per batch.
const BATCH: usize = 512;
/// Prompts decoded together at most (cache sequences): the yes/no reasoner asks three questions per
/// goal and one on the buffer; more prompts are decoded in groups of this many.
const SEQUENCES: usize = 16;
/// Prompt openings (a system message and the head of the user's turn) whose keys and values are kept
/// between calls (about a megabyte each), the least recently used one dropped for a new one: the
/// yes/no questions', the likelihood prompts', and room for more.
const ANCHORS: usize = 4;
/// Context length, tokens: the questions are a few hundred.
const CONTEXT: u32 = 4096;
/// First tokens reported.
const TOP: usize = 10;
/// Longest generated answer, tokens: a grammar-shaped decision is about 20, a raw plan of 12 waypoints
/// about 150.
const MAX_ANSWER_TOKENS: usize = 320;

/// Why the model could not be loaded or asked.
#[derive(Debug, thiserror::Error)]
pub enum LocalError {
    /// The file, the backend or the context could not be set up.
    #[error("{file}: {message}")]
    Load {
        /// The model file.
        file: String,
        /// What went wrong.
        message: String,
    },
}

/// What the worker is asked.
enum Task {
    /// The likeliest first tokens of the answer to each prompt.
    FirstTokens { prompts: Vec<Prompt> },
    /// An answer to `prompt` generated greedily under a GBNF grammar, at most `max_tokens` long.
    Generate {
        prompt: Prompt,
        grammar: String,
        max_tokens: usize,
    },
    /// The log-likelihood of each of these answers to `prompt`.
    Score { prompt: Prompt, answers: Vec<String> },
    /// The log-likelihood of `answer` after each of `prompts`.
    ScoreAfterEach { prompts: Vec<Prompt>, answer: String },
}

/// What the worker answers.
enum Outcome {
    FirstTokens(Vec<FirstTokens>),
    Generated {
        text: String,
        tokens: TokenUsage,
    },
    Scores {
        log_likelihoods: Vec<f64>,
        tokens: TokenUsage,
    },
    ScoresAfterEach(Vec<(f64, TokenUsage)>),
}

struct Job {
    task: Task,
    reply: tokio::sync::oneshot::Sender<Result<Outcome, String>>,
}

/// A GGUF model on its own thread. A clone is another handle on the same model and thread.
#[derive(Clone)]
pub struct LocalModel {
    jobs: mpsc::Sender<Job>,
    name: String,
}

impl LocalModel {
    /// Load `path` and start its worker, running llama.cpp on `threads` threads.
    pub fn load(path: &Path, threads: usize) -> Result<Self, LocalError> {
        let file = path.display().to_string();
        let name = path
            .file_stem()
            .map_or_else(|| file.clone(), |s| s.to_string_lossy().into_owned());
        let (jobs, queue) = mpsc::channel::<Job>();
        let (ready, started) = mpsc::channel::<Result<(), String>>();
        let path: PathBuf = path.to_path_buf();
        let threads = i32::try_from(threads.max(1)).unwrap_or(1);
        let model_name = name.clone();
        std::thread::Builder::new()
            .name("semnav-local".into())
            .spawn(move || worker(&path, threads, &model_name, &queue, &ready))
            .map_err(|e| LocalError::Load {
                file: file.clone(),
                message: e.to_string(),
            })?;
        match started.recv() {
            Ok(Ok(())) => Ok(LocalModel { jobs, name }),
            Ok(Err(message)) => Err(LocalError::Load { file, message }),
            Err(_) => Err(LocalError::Load {
                file,
                message: "the model thread ended while loading".into(),
            }),
        }
    }

    /// The model's name (its file's stem).
    pub fn name(&self) -> &str {
        &self.name
    }
}

/// What the worker thread keeps between calls.
struct Session<'m> {
    model: &'m LlamaModel,
    context: LlamaContext<'m>,
    template: LlamaChatTemplate,
    /// Tokens whose keys and values are in the cache, in order.
    cached: Vec<LlamaToken>,
    /// How many of the cached tokens are the shared prefix of prompts decoded together (their stem,
    /// or their common whole lines, [`Session::decode_tree`]), decoded as their opening ([`Anchor`])
    /// and the rest in one batch, from position 0, and still cached: their keys and values do not
    /// depend on what else was decoded.
    segment: usize,
    /// The openings kept ([`ANCHORS`] at most).
    anchors: Vec<Anchor>,
    /// Anchors used so far, to find the least recently used one.
    uses: u64,
    name: String,
}

/// A prompt's opening (its system turn and the head of the user's turn) as decoded on its own from
/// position 0 in an empty cache, kept to be put back in sequence 0 of an emptied cache: the same bits
/// in the same cells as decoding it again would give.
struct Anchor {
    tokens: Vec<LlamaToken>,
    state: SeqState,
    last_used: u64,
}

/// A prompt's tokens in the model's chat template, how many of them open it (the system message's
/// turn and the head of the user's turn, up to the user's text; 0 where the template does not open
/// with a system turn), and how many are its stem: the opening and the whole lines of the user's
/// text that the prompt marks as shared with the other questions of its decision ([`Prompt::stem`];
/// 0 where it marks none).
struct PromptTokens {
    tokens: Vec<LlamaToken>,
    opening: usize,
    stem: usize,
}

/// llama.cpp's backend: initialised once per process (a second `init` is an error), shared by every model.
fn backend() -> Result<&'static LlamaBackend, String> {
    static BACKEND: std::sync::OnceLock<Result<LlamaBackend, String>> = std::sync::OnceLock::new();
    BACKEND
        .get_or_init(|| LlamaBackend::init().map_err(|e| e.to_string()))
        .as_ref()
        .map_err(Clone::clone)
}

fn worker(
    path: &Path,
    threads: i32,
    name: &str,
    queue: &mpsc::Receiver<Job>,
    ready: &mpsc::Sender<Result<(), String>>,
) {
    // llama.cpp's own log lines would drown the command's output.
    llama_cpp_2::send_logs_to_tracing(llama_cpp_2::LogOptions::default().with_logs_enabled(false));
    let setup = || -> Result<(&'static LlamaBackend, LlamaModel), String> {
        let backend = backend()?;
        let model = LlamaModel::load_from_file(backend, path, &LlamaModelParams::default())
            .map_err(|e| format!("cannot load the model: {e}"))?;
        Ok((backend, model))
    };
    let (backend, model) = match setup() {
        Ok(v) => v,
        Err(e) => {
            let _ = ready.send(Err(e));
            return;
        }
    };
    let params = LlamaContextParams::default()
        .with_n_ctx(NonZeroU32::new(CONTEXT))
        .with_n_batch(BATCH as u32)
        .with_n_threads(threads)
        .with_n_threads_batch(threads)
        // Prompts decoded together share the cells of their common tokens.
        .with_n_seq_max(SEQUENCES as u32)
        .with_kv_unified(true);
    let session = model
        .chat_template(None)
        .map_err(|e| format!("the model has no chat template: {e}"))
        .and_then(|template| {
            let context = model
                .new_context(backend, params)
                .map_err(|e| format!("cannot create a context: {e}"))?;
            Ok(Session {
                model: &model,
                context,
                template,
                cached: Vec::new(),
                segment: 0,
                anchors: Vec::new(),
                uses: 0,
                name: name.to_string(),
            })
        });
    let mut session = match session {
        Ok(s) => s,
        Err(e) => {
            let _ = ready.send(Err(e));
            return;
        }
    };
    if ready.send(Ok(())).is_err() {
        return;
    }
    for job in queue {
        let result = session.run(job.task);
        let _ = job.reply.send(result);
    }
}

fn usage(prompt: usize, completion: usize) -> TokenUsage {
    TokenUsage {
        prompt: u32::try_from(prompt).unwrap_or(u32::MAX),
        completion: u32::try_from(completion).unwrap_or(u32::MAX),
    }
}

/// `ln(sum(exp(logits)))`: what a logit less it is the token's log-probability.
fn log_normaliser(logits: &[f32]) -> f64 {
    let max = logits.iter().copied().fold(f32::NEG_INFINITY, f32::max);
    f64::from(max) + logits.iter().map(|l| f64::from(l - max).exp()).sum::<f64>().ln()
}

impl Session<'_> {
    fn run(&mut self, task: Task) -> Result<Outcome, String> {
        match task {
            Task::FirstTokens { prompts } => {
                let tokens = self.all_prompt_tokens(&prompts)?;
                let mut all = Vec::with_capacity(tokens.len());
                for group in tokens.chunks(SEQUENCES) {
                    all.extend(self.first_tokens_together(group)?);
                }
                Ok(Outcome::FirstTokens(all))
            }
            Task::Generate {
                prompt,
                grammar,
                max_tokens,
            } => {
                let tokens = self.prompt_tokens(&prompt)?.tokens;
                self.generate(tokens, &grammar, max_tokens)
            }
            Task::Score { prompt, answers } => {
                let tokens = self.prompt_tokens(&prompt)?.tokens;
                self.score(&tokens, &answers)
            }
            Task::ScoreAfterEach { prompts, answer } => {
                let answer = self.answer_tokens(&answer);
                let mut all = Vec::with_capacity(prompts.len());
                for group in self.all_prompt_tokens(&prompts)?.chunks(SEQUENCES) {
                    all.extend(self.score_after_each(group, &answer)?);
                }
                Ok(Outcome::ScoresAfterEach(all))
            }
        }
    }

    /// An answer's tokens, the end-of-turn token included.
    fn answer_tokens(&self, answer: &str) -> Vec<LlamaToken> {
        let vocab = self.model.vocab();
        let end = vocab.eot();
        let end = if end.0 < 0 { vocab.eos() } else { end };
        let mut tokens = vocab.tokenize(answer.as_bytes(), false, false);
        tokens.push(end);
        tokens
    }

    fn all_prompt_tokens(&self, prompts: &[Prompt]) -> Result<Vec<PromptTokens>, String> {
        prompts.iter().map(|p| self.prompt_tokens(p)).collect()
    }

    /// The prompt in the model's chat template, as tokens.
    fn prompt_tokens(&self, prompt: &Prompt) -> Result<PromptTokens, String> {
        let message = |role: &str, text: &str| {
            LlamaChatMessage::new(role.into(), text.into()).map_err(|e| e.to_string())
        };
        let system = message("system", &prompt.system)?;
        let tokens = self.chat_tokens(&[system.clone(), message("user", &prompt.user)?], true)?;
        if tokens.is_empty() || tokens.len() >= CONTEXT as usize {
            return Err(format!(
                "the prompt has {} tokens; the context holds {CONTEXT}",
                tokens.len()
            ));
        }
        // The system turn, and the user's turn up to its text: what the prompt shares with the
        // same chat whose user says nothing.
        let turn = self.chat_tokens(std::slice::from_ref(&system), false)?;
        let silent = self.chat_tokens(&[system.clone(), message("user", "")?], false)?;
        let opening = if turn.len() < tokens.len() && tokens.starts_with(&turn) {
            let head = tokens.iter().zip(&silent).take_while(|(a, b)| a == b).count();
            head.clamp(turn.len(), tokens.len() - 1)
        } else {
            0
        };
        // The same chat whose user says only the stem: as many tokens as it shares with the
        // prompt, cut back to a whole line past the opening (the tokens at the cut may merge).
        let said = prompt
            .user
            .get(..prompt.stem)
            .filter(|said| opening > 0 && !said.is_empty());
        let stem = if let Some(said) = said {
            let stated = self.chat_tokens(&[system, message("user", said)?], false)?;
            let agreed = tokens.iter().zip(&stated).take_while(|(a, b)| a == b).count();
            (opening + 1..=agreed)
                .rev()
                .find(|&end| self.ends_line(tokens[end - 1]))
                .unwrap_or(0)
        } else {
            0
        };
        Ok(PromptTokens {
            tokens,
            opening,
            stem,
        })
    }

    /// Whether a token's text ends a line.
    fn ends_line(&self, token: LlamaToken) -> bool {
        self.model
            .vocab()
            .token_to_piece(token, false, None)
            .ends_with(b"\n")
    }

    fn chat_tokens(&self, chat: &[LlamaChatMessage], open_answer: bool) -> Result<Vec<LlamaToken>, String> {
        let text = self
            .model
            .apply_chat_template(&self.template, chat, open_answer)
            .map_err(|e| format!("chat template: {e}"))?;
        Ok(self.model.vocab().tokenize(text.as_bytes(), false, true))
    }

    /// Make the cache hold `tokens`, decoding only what the cached prefix does not already hold, and
    /// hand the logits of every position from `logits_from` on to `each` (position, logits). Positions
    /// from `logits_from` are decoded again even if cached: llama.cpp keeps logits of the last batch only.
    fn decode(
        &mut self,
        tokens: &[LlamaToken],
        logits_from: usize,
        mut each: impl FnMut(usize, &[f32]),
    ) -> Result<(), String> {
        if tokens.len() >= CONTEXT as usize {
            return Err(format!("{} tokens; the context holds {CONTEXT}", tokens.len()));
        }
        let shared = self
            .cached
            .iter()
            .zip(tokens)
            .take_while(|(a, b)| a == b)
            .count()
            .min(logits_from)
            .min(tokens.len().saturating_sub(1));
        self.context
            .clear_kv_cache_seq(Some(0), Some(shared as u32), None)
            .map_err(|e| e.to_string())?;
        self.cached.truncate(shared);
        self.segment = self.segment.min(shared);
        let mut batch = LlamaBatch::new(BATCH, 1);
        for (start, chunk) in tokens[shared..]
            .chunks(BATCH)
            .enumerate()
            .map(|(k, c)| (shared + k * BATCH, c))
        {
            batch.clear();
            for (i, token) in chunk.iter().enumerate() {
                batch
                    .add(*token, (start + i) as i32, &[0], start + i >= logits_from)
                    .map_err(|e| e.to_string())?;
            }
            self.context
                .decode(&mut batch)
                .map_err(|e| format!("decode: {e}"))?;
            self.cached.extend_from_slice(chunk);
            for i in (0..chunk.len()).filter(|i| start + i >= logits_from) {
                each(start + i, self.context.get_logits_ith(i as i32));
            }
        }
        Ok(())
    }

    /// The first tokens after one prompt or several, decoded together as a tree
    /// ([`Self::decode_tree`]; one prompt is a tree of one branch, its prefix reused or decoded as
    /// any other's).
    fn first_tokens_together(&mut self, prompts: &[PromptTokens]) -> Result<Vec<FirstTokens>, String> {
        let ends: Vec<usize> = prompts.iter().map(|p| p.tokens.len() - 1).collect();
        let mut last_logits: Vec<Option<Vec<f32>>> = vec![None; prompts.len()];
        self.decode_tree(prompts, &ends, |node, logits| {
            for &s in &node.sequences {
                if node.position == ends[s as usize] {
                    last_logits[s as usize] = Some(logits.to_vec());
                }
            }
        })?;
        last_logits
            .iter()
            .zip(prompts)
            .map(|(l, p)| {
                let l = l.as_deref().ok_or("no logits for a prompt's last token")?;
                Ok(self.top_tokens(l, p.tokens.len()))
            })
            .collect()
    }

    /// The log-likelihood of `answer` (its tokens) after each of `prompts`, decoded together as a
    /// tree ([`Self::decode_tree`]).
    fn score_after_each(
        &mut self,
        prompts: &[PromptTokens],
        answer: &[LlamaToken],
    ) -> Result<Vec<(f64, TokenUsage)>, String> {
        // Each prompt with the answer; the logits at position p predict the token at p + 1, so the
        // answer's last token is not decoded.
        let whole: Vec<Vec<LlamaToken>> = prompts
            .iter()
            .map(|p| p.tokens.iter().chain(answer).copied().collect())
            .collect();
        let heads: Vec<PromptTokens> = whole
            .iter()
            .zip(prompts)
            .map(|(w, p)| PromptTokens {
                tokens: w[..w.len() - 1].to_vec(),
                opening: p.opening,
                stem: p.stem,
            })
            .collect();
        let from: Vec<usize> = prompts.iter().map(|p| p.tokens.len() - 1).collect();
        let mut sums = vec![0.0; prompts.len()];
        self.decode_tree(&heads, &from, |node, logits| {
            let norm = log_normaliser(logits);
            for &s in &node.sequences {
                let s = s as usize;
                if node.position >= from[s] {
                    let next = whole[s][node.position + 1].0 as usize;
                    sums[s] += f64::from(logits[next]) - norm;
                }
            }
        })?;
        Ok(sums
            .into_iter()
            .zip(prompts)
            .map(|(lp, p)| (lp, usage(p.tokens.len(), answer.len())))
            .collect())
    }

    /// Several prompts decoded together as a tree of tokens, prompt `k` in cache sequence `k`: a token
    /// that prompts agree on up to it is decoded once, in all their sequences; `each` gets the logits
    /// of every node at a position from `logits_from[k]` on of some prompt `k` through it.
    ///
    /// The stem all of them mark (for the yes/no questions, the system message, what the robot knows
    /// and the mission), or else the whole lines common to all (for the likelihoods, the opening),
    /// is reused if the cache holds all of it as an earlier call like this one left it, so every
    /// call on one decision's questions, a single question too, shares it; otherwise the cache is
    /// emptied and it is decoded anew: the opening, when the prompts share one, put back from its
    /// [`Anchor`] (or decoded on its own and kept as one), and the rest in one batch. The rest of
    /// the tree follows in batches of [`BATCH`] tokens. Each prompt's logits thus do not depend on
    /// what was decoded before (llama.cpp's sums depend on how a prompt is split into batches and
    /// where its cells lie). The cache is left holding the last prompt, in sequence 0, or, after a
    /// failure, nothing (no opening kept either).
    fn decode_tree(
        &mut self,
        prompts: &[PromptTokens],
        logits_from: &[usize],
        each: impl FnMut(&Node<LlamaToken>, &[f32]),
    ) -> Result<(), String> {
        let decoded = self.try_decode_tree(prompts, logits_from, each);
        if decoded.is_err() {
            // Sequences other than 0 may hold cells now, and a kept opening may be what failed:
            // start afresh.
            self.context.clear_kv_cache();
            self.cached.clear();
            self.segment = 0;
            self.anchors.clear();
        }
        decoded
    }

    fn try_decode_tree(
        &mut self,
        prompts: &[PromptTokens],
        logits_from: &[usize],
        mut each: impl FnMut(&Node<LlamaToken>, &[f32]),
    ) -> Result<(), String> {
        let first = &prompts.first().ok_or("no prompt to decode")?.tokens;
        // The common prefix, short of every position whose logits are wanted.
        let shared = (0..first.len())
            .take_while(|&i| {
                prompts
                    .iter()
                    .zip(logits_from)
                    .all(|(p, &wanted)| i < wanted && i + 1 < p.tokens.len() && p.tokens[i] == first[i])
            })
            .count();
        let opening = prompts[0].opening;
        let anchored = opening > 0 && opening <= shared && prompts.iter().all(|p| p.opening == opening);
        let floor = if anchored { opening } else { 0 };
        // Of it, the stem all the prompts mark (the same tokens whichever call asks them), or else
        // its whole lines (and at least the opening).
        let stem = prompts[0].stem;
        let common = if anchored && stem > opening && stem <= shared && prompts.iter().all(|p| p.stem == stem)
        {
            stem
        } else {
            (floor + 1..=shared)
                .rev()
                .find(|&p| self.ends_line(first[p - 1]))
                .unwrap_or(floor)
        };
        let kv = |e: llama_cpp_2::context::kv_cache::KvCacheConversionError| e.to_string();
        if self.segment != common || self.cached.get(..common) != Some(&first[..common]) {
            self.context.clear_kv_cache();
            self.cached.clear();
            if anchored {
                self.put_back(&first[..opening])?;
            }
            if common > self.cached.len() {
                self.decode(&first[..common], common - 1, |_, _| {})?;
            }
            self.segment = common;
        }
        self.context
            .clear_kv_cache_seq(Some(0), Some(common as u32), None)
            .map_err(kv)?;
        self.cached.truncate(common);
        for seq in 1..prompts.len() as i32 {
            self.context
                .copy_kv_cache_seq(0, seq, Some(0), Some(common as u32))
                .map_err(kv)?;
        }
        let tokens: Vec<&[LlamaToken]> = prompts.iter().map(|p| p.tokens.as_slice()).collect();
        let tree =
            PromptTree::new(&tokens, common, logits_from).ok_or("a prompt ends inside the shared prefix")?;
        let mut batch = LlamaBatch::new(BATCH, prompts.len() as i32);
        for chunk in tree.nodes.chunks(BATCH) {
            batch.clear();
            for node in chunk {
                batch
                    .add(node.token, node.position as i32, &node.sequences, node.logits)
                    .map_err(|e| e.to_string())?;
            }
            self.context
                .decode(&mut batch)
                .map_err(|e| format!("decode: {e}"))?;
            for (i, node) in chunk.iter().enumerate().filter(|(_, n)| n.logits) {
                each(node, self.context.get_logits_ith(i as i32));
            }
        }
        // Keep the last prompt only, as sequence 0 (moved there unless it is sequence 0: a single
        // prompt's cells must not be cleared after the copy onto themselves).
        let last = prompts.len() as i32 - 1;
        self.context.llama_kv_cache_seq_keep(last);
        if last > 0 {
            self.context.copy_kv_cache_seq(last, 0, None, None).map_err(kv)?;
            self.context
                .clear_kv_cache_seq(Some(last as u32), None, None)
                .map_err(kv)?;
        }
        self.cached.clone_from(&prompts[prompts.len() - 1].tokens);
        Ok(())
    }

    /// Make the emptied cache hold the opening `tokens` in sequence 0: put back from its anchor,
    /// or decoded on its own and kept as one (in place of the least recently used when [`ANCHORS`]
    /// are kept).
    fn put_back(&mut self, tokens: &[LlamaToken]) -> Result<(), String> {
        self.uses += 1;
        if let Some(anchor) = self.anchors.iter_mut().find(|a| a.tokens == tokens) {
            anchor.last_used = self.uses;
            self.context
                .state_seq_set(&anchor.state, 0)
                .map_err(|e| format!("cannot put a prompt's opening back: {e}"))?;
            self.cached = tokens.to_vec();
            return Ok(());
        }
        self.decode(tokens, tokens.len() - 1, |_, _| {})?;
        let state = self
            .context
            .state_seq_get(0, LlamaStateSeqFlags::empty())
            .map_err(|e| format!("cannot keep a prompt's opening: {e}"))?;
        if self.anchors.len() >= ANCHORS {
            let oldest = (0..self.anchors.len()).min_by_key(|&k| self.anchors[k].last_used);
            if let Some(k) = oldest {
                self.anchors.swap_remove(k);
            }
        }
        self.anchors.push(Anchor {
            tokens: tokens.to_vec(),
            state,
            last_used: self.uses,
        });
        Ok(())
    }

    /// The [`TOP`] likeliest next tokens after a prompt of `prompt_len` tokens, from its last logits.
    fn top_tokens(&self, logits: &[f32], prompt_len: usize) -> FirstTokens {
        let log_sum = log_normaliser(logits);
        let mut order: Vec<usize> = (0..logits.len()).collect();
        let nth = TOP.min(order.len() - 1);
        order.select_nth_unstable_by(nth, |a, b| logits[*b].total_cmp(&logits[*a]));
        order.truncate(TOP);
        order.sort_by(|a, b| logits[*b].total_cmp(&logits[*a]));
        let vocab = self.model.vocab();
        let top = order
            .into_iter()
            .map(|i| {
                let token = LlamaToken(i as i32);
                let piece = String::from_utf8_lossy(&vocab.token_to_piece(token, false, None)).into_owned();
                (piece, f64::from(logits[i]) - log_sum)
            })
            .collect();
        FirstTokens {
            top,
            model: self.name.clone(),
            tokens: Some(usage(prompt_len, 0)),
        }
    }

    /// Greedy decoding under `grammar` until the model ends its answer (the grammar lets it end only
    /// where the answer is complete) or `max_tokens` are written.
    fn generate(
        &mut self,
        mut tokens: Vec<LlamaToken>,
        grammar: &str,
        max_tokens: usize,
    ) -> Result<Outcome, String> {
        let prompt_len = tokens.len();
        let mut sampler = LlamaSampler::chain_simple([
            LlamaSampler::grammar(self.model, grammar, "root").map_err(|e| format!("grammar: {e}"))?,
            LlamaSampler::greedy(),
        ]);
        let vocab = self.model.vocab();
        let mut text = Vec::new();
        for _ in 0..max_tokens {
            let mut logits = Vec::new();
            self.decode(&tokens, tokens.len() - 1, |_, l| logits = l.to_vec())?;
            let mut candidates = LlamaTokenDataArray::from_iter(
                logits
                    .iter()
                    .enumerate()
                    .map(|(i, &l)| LlamaTokenData::new(LlamaToken(i as i32), l, 0.0)),
                false,
            );
            candidates.apply_sampler(&mut sampler);
            let token = candidates
                .selected_token()
                .ok_or("the grammar admits no token here")?;
            sampler.accept(token);
            if vocab.is_eog(token) {
                break;
            }
            text.extend(vocab.token_to_piece(token, false, None));
            tokens.push(token);
        }
        Ok(Outcome::Generated {
            text: String::from_utf8_lossy(&text).into_owned(),
            tokens: usage(prompt_len, tokens.len() - prompt_len),
        })
    }

    /// The log-likelihood of each answer after the prompt, its end-of-turn token included. An answer
    /// sharing its first tokens with the one before reuses their log-probabilities.
    fn score(&mut self, prompt: &[LlamaToken], answers: &[String]) -> Result<Outcome, String> {
        let mut scores = Vec::with_capacity(answers.len());
        let mut previous: (Vec<LlamaToken>, Vec<f64>) = (Vec::new(), Vec::new());
        let mut decoded = 0;
        for answer in answers {
            let own = self.answer_tokens(answer);
            let common = previous.0.iter().zip(&own).take_while(|(a, b)| a == b).count();
            let mut lps = previous.1[..common].to_vec();
            let whole: Vec<LlamaToken> = prompt.iter().chain(&own).copied().collect();
            // The logits at position p predict the token at p + 1.
            let from = prompt.len() + common - 1;
            self.decode(&whole[..whole.len() - 1], from, |pos, logits| {
                let next = whole[pos + 1].0 as usize;
                lps.push(f64::from(logits[next]) - log_normaliser(logits));
            })?;
            decoded += own.len() - common;
            scores.push(lps.iter().sum());
            previous = (own, lps);
        }
        Ok(Outcome::Scores {
            log_likelihoods: scores,
            tokens: usage(prompt.len(), decoded),
        })
    }
}

impl LocalModel {
    async fn ask(&self, task: Task) -> Result<Outcome, BackendError> {
        let (reply, answer) = tokio::sync::oneshot::channel();
        self.jobs
            .send(Job { task, reply })
            .map_err(|_| BackendError::Failed("the model thread has stopped".into()))?;
        answer
            .await
            .map_err(|_| BackendError::Failed("the model thread dropped the question".into()))?
            .map_err(BackendError::Failed)
    }
}

#[async_trait]
impl FirstTokenScorer for LocalModel {
    fn name(&self) -> &str {
        "local"
    }

    async fn first_tokens(&self, prompt: &Prompt) -> Result<FirstTokens, BackendError> {
        let mut all = self.first_tokens_of_all(std::slice::from_ref(prompt)).await?;
        all.pop()
            .ok_or_else(|| BackendError::Failed("the model thread answered nothing".into()))
    }

    /// All prompts in one job: decoded together as a tree of tokens (see the session's
    /// `first_tokens_together`).
    async fn first_tokens_of_all(&self, prompts: &[Prompt]) -> Result<Vec<FirstTokens>, BackendError> {
        let task = Task::FirstTokens {
            prompts: prompts.to_vec(),
        };
        match self.ask(task).await? {
            Outcome::FirstTokens(all) if all.len() == prompts.len() => Ok(all),
            _ => Err(BackendError::Failed(
                "the model thread answered another question".into(),
            )),
        }
    }
}

#[async_trait]
impl Backend for LocalModel {
    fn name(&self) -> &str {
        "local"
    }

    /// Generation under the grammar of `schema` ([`semnav_reason::grammar::gbnf`]).
    async fn complete(&self, prompt: &Prompt, schema: &Value) -> Result<Reply, BackendError> {
        let grammar = gbnf(schema).map_err(|e| BackendError::Failed(e.to_string()))?;
        let task = Task::Generate {
            prompt: prompt.clone(),
            grammar,
            max_tokens: MAX_ANSWER_TOKENS,
        };
        match self.ask(task).await? {
            Outcome::Generated { text, tokens } => Ok(Reply {
                text,
                model: self.name.clone(),
                tokens: Some(tokens),
            }),
            _ => Err(BackendError::Failed(
                "the model thread answered another question".into(),
            )),
        }
    }
}

#[async_trait]
impl AnswerScorer for LocalModel {
    fn name(&self) -> &str {
        "local"
    }

    async fn score(&self, prompt: &Prompt, answers: &[String]) -> Result<Scores, BackendError> {
        let task = Task::Score {
            prompt: prompt.clone(),
            answers: answers.to_vec(),
        };
        match self.ask(task).await? {
            Outcome::Scores {
                log_likelihoods,
                tokens,
            } => Ok(Scores {
                log_likelihoods,
                model: self.name.clone(),
                tokens: Some(tokens),
            }),
            _ => Err(BackendError::Failed(
                "the model thread answered another question".into(),
            )),
        }
    }

    /// All prompts in one job, decoded together as a tree of tokens, the answer after each.
    async fn score_after_each(&self, prompts: &[Prompt], answer: &str) -> Result<Vec<Scores>, BackendError> {
        let task = Task::ScoreAfterEach {
            prompts: prompts.to_vec(),
            answer: answer.to_string(),
        };
        match self.ask(task).await? {
            Outcome::ScoresAfterEach(all) if all.len() == prompts.len() => Ok(all
                .into_iter()
                .map(|(lp, tokens)| Scores {
                    log_likelihoods: vec![lp],
                    model: self.name.clone(),
                    tokens: Some(tokens),
                })
                .collect()),
            _ => Err(BackendError::Failed(
                "the model thread answered another question".into(),
            )),
        }
    }
}
