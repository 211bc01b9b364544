// CQL(H)'s conservative term for one critic (Kumar et al. 2020):
//   L_cql = weight * ( E_s[ T logsumexp_k( v_k(s) / T ) ] - E_s[ Q(s, a_data) ] )
// where for each state s the 3N values v_k are
//   Q(s, a_unif) + |A| ln 2          N uniform actions on [-1,1]^A (minus their log-density)
//   Q(s, a~pi(s)) - log pi(a|s)      N policy actions at s
//   Q(s, a~pi(s')) - log pi(a|s')    N policy actions at the next state, valued at s
// The log-probabilities are constants here (detached): only the critic's parameters get gradients.
#pragma once

#include <siglab/nn/q_function.hpp>

namespace siglab::algorithms {

// The critic's input of the term: (3N + 1) n columns. Column (b N + r) n + i is sample r of block
// b (0 uniform, 1 pi(s), 2 pi(s')) for state i; columns 3Nn + i hold state i with its data action.
// offset (1 x 3Nn) is what each of the first 3Nn values adds to Q (|A| ln 2, or -log pi).
struct PenaltyInput {
  nn::ConstMatMap obs;     // (obs_dim x (3N+1) n)
  nn::ConstMatMap act;     // (act_dim x (3N+1) n)
  nn::ConstMatMap offset;  // (1 x 3Nn)
  int n;                   // states
  int samples;             // N
  // States per forward/backward pass: their (3N + 1) columns are gathered and passed through the
  // critic together, so its 3N x n-column activations never have to leave the cache at once.
  int chunk_states = 32;
};

// Scratch of conservative_penalty, reused between calls (no allocation in steady state).
struct PenaltyScratch {
  nn::QWorkspace ws;
  nn::Tensor obs, act, dq;  // one chunk's columns and its dL/dQ
};

// The term's value; adds weight * its gradients to q's parameter gradients (accumulate).
double conservative_penalty(nn::QFunction& q, PenaltyScratch& scratch, const PenaltyInput& in, float weight,
                            float temperature);

}  // namespace siglab::algorithms
