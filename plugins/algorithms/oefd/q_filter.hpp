// OEFD's behaviour-cloning loss with the Q-filter (Nair et al. 2018):
//   l_j = ||pi(s_j) - a_j||^2,  f_j = 1[Q1(s_j, a_j) > Q1(s_j, pi(s_j))]  (no gradient through f)
//   L_BC = sum_j l_j f_j / sum_j f_j   (0 when no sample passes the filter)
// over a batch of demonstration pairs (s_j, a_j).
#pragma once

#include <siglab/nn/matrix.hpp>

namespace siglab::algorithms {

struct BcLoss {
  double loss;  // L_BC (unweighted)
  int kept;     // samples that passed the filter
};

// The filter alone: 1 where the demo action's Q is higher than the policy action's, else 0.
// q_demo, q_policy, filter: (1 x m).
void q_filter(nn::ConstMatMap q_demo, nn::ConstMatMap q_policy, nn::MatMap filter);

// L_BC of policy actions pi (A x m) against demo actions (A x m) under filter (1 x m), and
// d_pi = weight * dL_BC/dpi (A x m, overwritten).
BcLoss filtered_bc_loss(nn::ConstMatMap pi, nn::ConstMatMap demo_action, nn::ConstMatMap filter, float weight,
                        nn::MatMap d_pi);

}  // namespace siglab::algorithms
