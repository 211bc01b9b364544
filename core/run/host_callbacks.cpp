#include <siglab/run/host_callbacks.hpp>

#include <siglab/sdk/types.hpp>

#include <algorithm>
#include <cmath>
#include <exception>

namespace siglab::run {
namespace {

// The last_error of every table: NULL after a call that succeeded.
template <class Context>
const char* last_error_cb(void* ctx) {
  const std::string& e = static_cast<Context*>(ctx)->error;
  return e.empty() ? nullptr : e.c_str();
}

// Fills rows of the context's storage with `fill` and hands the caller a view of them (written
// up to the caller's struct_size). Refuses an empty buffer, a missing out and n = 0.
template <class Fill>
siglab_status hand_out(SamplerContext& c, const char* call, uint32_t n, uint32_t seq_len, siglab_batch* out, Fill fill) {
  c.error.clear();
  if (out == nullptr || n == 0 || c.buffer->size() == 0) {
    c.error = std::string(call) + ": " +
              (out == nullptr ? "NULL out" : n == 0 ? "n is 0" : "the buffer holds no transition yet");
    return SIGLAB_E_BAD_STATE;
  }
  c.storage.resize(n, seq_len, c.buffer->obs_dim(), c.buffer->act_dim());
  fill();
  sdk::write_sized(out, c.storage.view());
  return SIGLAB_OK;
}

siglab_status sample_cb(void* ctx, uint32_t n, uint32_t seq_len, siglab_batch* out) {
  auto& c = *static_cast<SamplerContext*>(ctx);
  seq_len = std::max<uint32_t>(seq_len, 1);
  return hand_out(c, "sample", n, seq_len, out, [&] { c.buffer->sample_into(*c.rng, n, seq_len, c.storage, 0); });
}

uint64_t size_cb(void* ctx) { return static_cast<SamplerContext*>(ctx)->buffer->size(); }

siglab_status sample_distinct_cb(void* ctx, uint32_t n, siglab_batch* out) {
  auto& c = *static_cast<SamplerContext*>(ctx);
  // min(n, size) rows: a buffer smaller than the request gives all it holds, once each.
  const uint32_t m = uint32_t(std::min<uint64_t>(n, c.buffer->size()));
  return hand_out(c, "sample_distinct", m, 1, out, [&] { c.buffer->sample_distinct_into(*c.rng, m, c.storage, 0); });
}

siglab_status read_cb(void* ctx, uint64_t first, uint32_t n, siglab_batch* out) {
  auto& c = *static_cast<SamplerContext*>(ctx);
  const uint64_t size = c.buffer->size();
  if (n == 0 || first > size || n > size - first) {
    c.error = "read: transitions [" + std::to_string(first) + ", " + std::to_string(first + n) + ") of the " +
              std::to_string(size) + " stored: first + n must be at most the size, n at least 1";
    return SIGLAB_E_INVALID_ARGUMENT;
  }
  return hand_out(c, "read", n, 1, out, [&] { c.buffer->read_into(first, n, c.storage, 0); });
}

siglab_status policy_cb(void* ctx, const float* obs, uint32_t n, uint32_t /*obs_dim*/, int32_t deterministic,
                        float* act, uint32_t /*act_dim*/) {
  auto* c = static_cast<PolicyContext*>(ctx);
  c->error.clear();
  try {
    c->algorithm->act(obs, n, deterministic != 0, act);
    return SIGLAB_OK;
  } catch (const std::exception& e) {
    c->error = e.what();
    return SIGLAB_E_INTERNAL;
  }
}

bool all_finite(const float* v, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

// Nothing non-finite enters the imagined buffer: a whole batch is refused before any of it is
// stored, and the reason is kept so that the run's failure names the generator and what it sent.
siglab_status append_cb(void* ctx, const siglab_batch* t) {
  auto* c = static_cast<SinkContext*>(ctx);
  c->error.clear();
  if (t == nullptr || t->seq_len > 1 || t->obs_dim != c->imagined->obs_dim() || t->act_dim != c->imagined->act_dim()) {
    c->error = "the imagined batch's shape does not match the task";
    return SIGLAB_E_INVALID_ARGUMENT;
  }
  for (uint32_t i = 0; i < t->n; ++i) {
    const char* bad = !std::isfinite(t->reward[i])                                      ? "reward"
                      : !all_finite(t->obs + size_t(i) * t->obs_dim, t->obs_dim)         ? "obs"
                      : !all_finite(t->next_obs + size_t(i) * t->obs_dim, t->obs_dim)    ? "next_obs"
                      : !all_finite(t->act + size_t(i) * t->act_dim, t->act_dim)         ? "act"
                                                                                         : nullptr;
    if (bad) {
      c->error = "imagined transition " + std::to_string(i) + " of " + std::to_string(t->n) + " has a non-finite " + bad;
      return SIGLAB_E_NUMERIC;
    }
  }
  for (uint32_t i = 0; i < t->n; ++i) {
    c->imagined->add(t->obs + size_t(i) * t->obs_dim, t->act + size_t(i) * t->act_dim, t->reward[i],
                     t->next_obs + size_t(i) * t->obs_dim, t->mask ? t->mask[i] : 1.0f, false, true);
  }
  const bool terminal = t->n > 0 && t->mask && t->mask[t->n - 1] == 0.0f;
  c->imagined->end_episode(terminal, -1.0);  // imagined data has no Monte Carlo return
  c->appended += t->n;
  return SIGLAB_OK;
}

}  // namespace

siglab_sampler sampler_table(SamplerContext& c) {
  return {sizeof(siglab_sampler), &c, &sample_cb, &size_cb, &sample_distinct_cb, &read_cb, &last_error_cb<SamplerContext>};
}

siglab_policy policy_table(PolicyContext& c) {
  return {sizeof(siglab_policy), &c, &policy_cb, &last_error_cb<PolicyContext>};
}

siglab_transition_sink sink_table(SinkContext& c) {
  return {sizeof(siglab_transition_sink), &c, &append_cb, &last_error_cb<SinkContext>};
}

}  // namespace siglab::run
