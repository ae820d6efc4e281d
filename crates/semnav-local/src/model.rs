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
use llama_cpp_2::token::LlamaToken;

use semnav_reason::prompt::Prompt;
use semnav_reason::reasoner::{BackendError, TokenUsage};
use semnav_reason::yesno::{FirstTokenScorer, FirstTokens};

/// Tokens decoded per batch.
const BATCH: usize = 512;
/// Context length, tokens: the questions are a few hundred.
const CONTEXT: u32 = 4096;
/// First tokens reported.
const TOP: usize = 10;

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

struct Job {
    prompt: Prompt,
    reply: tokio::sync::oneshot::Sender<Result<FirstTokens, BackendError>>,
}

/// A GGUF model on its own thread.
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
    name: String,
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
    let setup = || -> Result<(LlamaBackend, LlamaModel), String> {
        let backend = LlamaBackend::init().map_err(|e| e.to_string())?;
        let model = LlamaModel::load_from_file(&backend, path, &LlamaModelParams::default())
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
        .with_n_threads_batch(threads);
    let session = model
        .chat_template(None)
        .map_err(|e| format!("the model has no chat template: {e}"))
        .and_then(|template| {
            let context = model
                .new_context(&backend, params)
                .map_err(|e| format!("cannot create a context: {e}"))?;
            Ok(Session {
                model: &model,
                context,
                template,
                cached: Vec::new(),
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
        let result = session.first_tokens(&job.prompt).map_err(BackendError::Failed);
        let _ = job.reply.send(result);
    }
}

impl Session<'_> {
    fn first_tokens(&mut self, prompt: &Prompt) -> Result<FirstTokens, String> {
        let chat = [
            LlamaChatMessage::new("system".into(), prompt.system.clone()),
            LlamaChatMessage::new("user".into(), prompt.user.clone()),
        ]
        .into_iter()
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| e.to_string())?;
        let text = self
            .model
            .apply_chat_template(&self.template, &chat, true)
            .map_err(|e| format!("chat template: {e}"))?;
        let vocab = self.model.vocab();
        let tokens = vocab.tokenize(text.as_bytes(), false, true);
        if tokens.is_empty() || tokens.len() >= CONTEXT as usize {
            return Err(format!(
                "the prompt has {} tokens; the context holds {CONTEXT}",
                tokens.len()
            ));
        }
        // Keep the cached prefix the prompt shares; the last token is always decoded again for its logits.
        let shared = self
            .cached
            .iter()
            .zip(&tokens)
            .take_while(|(a, b)| a == b)
            .count()
            .min(tokens.len() - 1);
        self.context
            .clear_kv_cache_seq(Some(0), Some(shared as u32), None)
            .map_err(|e| e.to_string())?;
        self.cached.truncate(shared);
        let mut batch = LlamaBatch::new(BATCH, 1);
        for (start, chunk) in tokens[shared..]
            .chunks(BATCH)
            .enumerate()
            .map(|(k, c)| (shared + k * BATCH, c))
        {
            batch.clear();
            for (i, token) in chunk.iter().enumerate() {
                let pos = start + i;
                let last = pos + 1 == tokens.len();
                batch
                    .add(*token, pos as i32, &[0], last)
                    .map_err(|e| e.to_string())?;
            }
            self.context
                .decode(&mut batch)
                .map_err(|e| format!("decode: {e}"))?;
            self.cached.extend_from_slice(chunk);
        }
        let logits = self.context.get_logits_ith(batch.n_tokens() - 1);
        let max = logits.iter().copied().fold(f32::NEG_INFINITY, f32::max);
        let log_sum = f64::from(max) + logits.iter().map(|l| f64::from(l - max).exp()).sum::<f64>().ln();
        let mut order: Vec<usize> = (0..logits.len()).collect();
        let nth = TOP.min(order.len() - 1);
        order.select_nth_unstable_by(nth, |a, b| logits[*b].total_cmp(&logits[*a]));
        order.truncate(TOP);
        order.sort_by(|a, b| logits[*b].total_cmp(&logits[*a]));
        let top = order
            .into_iter()
            .map(|i| {
                let token = LlamaToken(i as i32);
                let piece = String::from_utf8_lossy(&vocab.token_to_piece(token, false, None)).into_owned();
                (piece, f64::from(logits[i]) - log_sum)
            })
            .collect();
        Ok(FirstTokens {
            top,
            model: self.name.clone(),
            tokens: Some(TokenUsage {
                prompt: u32::try_from(tokens.len()).unwrap_or(u32::MAX),
                completion: 0,
            }),
        })
    }
}

#[async_trait]
impl FirstTokenScorer for LocalModel {
    fn name(&self) -> &str {
        "local"
    }

    async fn first_tokens(&self, prompt: &Prompt) -> Result<FirstTokens, BackendError> {
        let (reply, answer) = tokio::sync::oneshot::channel();
        self.jobs
            .send(Job {
                prompt: prompt.clone(),
                reply,
            })
            .map_err(|_| BackendError::Failed("the model thread has stopped".into()))?;
        answer
            .await
            .map_err(|_| BackendError::Failed("the model thread dropped the question".into()))?
    }
}
