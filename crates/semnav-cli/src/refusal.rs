//! A server's refusal of the configuration, kept for the command's exit status: a model server that
//! answers 401, 403 or 404 refuses every call the same way, so the first refusal is remembered, later calls
//! fail with it at once (no network), and the command ends as bad input (exit 2) with the server's words,
//! after the run's fallbacks have kept the robot safe.

use std::sync::{Arc, OnceLock};

use async_trait::async_trait;
use semnav_reason::prompt::Prompt;
use semnav_reason::reasoner::{Backend, BackendError, Reply};
use semnav_reason::yesno::{FirstTokenScorer, FirstTokens};
use serde_json::Value;

/// The first refusal of any watched backend of one command.
#[derive(Debug, Clone, Default)]
pub struct Refusal(Arc<OnceLock<String>>);

impl Refusal {
    /// The server's words, if a watched backend was refused.
    pub fn get(&self) -> Option<&str> {
        self.0.get().map(String::as_str)
    }

    /// `backend`, its refusals kept here.
    pub fn watch<B>(&self, backend: B) -> Watched<B> {
        Watched {
            inner: backend,
            refusal: self.clone(),
        }
    }

    fn before_call(&self) -> Result<(), BackendError> {
        match self.get() {
            Some(words) => Err(BackendError::Refused(words.to_string())),
            None => Ok(()),
        }
    }

    fn after_call<T>(&self, result: Result<T, BackendError>) -> Result<T, BackendError> {
        if let Err(BackendError::Refused(words)) = &result {
            let _ = self.0.set(words.clone());
        }
        result
    }
}

/// A backend whose refusals a [`Refusal`] keeps.
pub struct Watched<B> {
    inner: B,
    refusal: Refusal,
}

#[async_trait]
impl<B: Backend> Backend for Watched<B> {
    fn name(&self) -> &str {
        self.inner.name()
    }

    async fn complete(&self, prompt: &Prompt, schema: &Value) -> Result<Reply, BackendError> {
        self.refusal.before_call()?;
        self.refusal.after_call(self.inner.complete(prompt, schema).await)
    }
}

#[async_trait]
impl<B: FirstTokenScorer> FirstTokenScorer for Watched<B> {
    fn name(&self) -> &str {
        self.inner.name()
    }

    async fn first_tokens(&self, prompt: &Prompt) -> Result<FirstTokens, BackendError> {
        self.refusal.before_call()?;
        self.refusal.after_call(self.inner.first_tokens(prompt).await)
    }

    async fn first_tokens_of_all(&self, prompts: &[Prompt]) -> Result<Vec<FirstTokens>, BackendError> {
        self.refusal.before_call()?;
        self.refusal
            .after_call(self.inner.first_tokens_of_all(prompts).await)
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use std::sync::atomic::{AtomicU32, Ordering};

    struct Refusing(AtomicU32);

    #[async_trait]
    impl Backend for Refusing {
        fn name(&self) -> &str {
            "refusing"
        }
        async fn complete(&self, _: &Prompt, _: &Value) -> Result<Reply, BackendError> {
            self.0.fetch_add(1, Ordering::SeqCst);
            Err(BackendError::Refused("HTTP 401: no".into()))
        }
    }

    #[tokio::test]
    async fn the_first_refusal_is_kept_and_answers_later_calls() {
        let refusal = Refusal::default();
        let backend = refusal.watch(Refusing(AtomicU32::new(0)));
        let prompt = Prompt::new(String::new(), String::new());
        for _ in 0..3 {
            let e = backend.complete(&prompt, &Value::Null).await.unwrap_err();
            assert_eq!(e, BackendError::Refused("HTTP 401: no".into()));
        }
        assert_eq!(backend.inner.0.load(Ordering::SeqCst), 1);
        assert_eq!(refusal.get(), Some("HTTP 401: no"));
    }
}
