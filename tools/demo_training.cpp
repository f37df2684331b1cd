#include "tools/demo_training.h"

namespace emnav::tools {

agent::RunSpec demoTraining() {
  agent::RunSpec s;
  // 3000 rather than 2250: with the texts of round 6 the NDH figure still rose at 2250
  // (best val_unseen progress 4.25 / 4.23 m against 4.00 / 4.13, seeds 1 / 2; docs/results/agent-notebook.md
  // "Tuning, round 6"). Costs about 3 more minutes.
  s.iterations = 3000;
  // The last answer rather than the whole dialog: the oracle answers from where the navigator
  // stands, so older answers describe routes from elsewhere, and with them the agent learnt
  // to follow late answers badly (val_unseen NDH after 1500 iterations: 1.45 m with `all`,
  // 2.92 m with `t0,ai`; docs/results/agent-notebook.md "Tuning, round 2"). Also 1.5x cheaper per iteration,
  // which pays for the longer run.
  s.ndh_inputs = "t0,ai";
  // The learning rate decays linearly to this fraction of its start over the run, so that the
  // last evaluations do not swing as much (docs/results/agent-notebook.md "Tuning, round 3").
  s.train.learner.lr_final_fraction = 0.1;
  s.eval_every = 250;
  // Checkpoints are chosen on val_unseen; val_seen and test are read once, at the end. An
  // evaluation of val_seen every 250 iterations cost the demo 10 % of its training stage.
  s.eval_splits = {"val_unseen"};
  // Agent training on both cores: one model replica per core, 1.42x the iterations per second
  // of one worker on this idle machine (`emnav bench train --workers 1,2`, docs/results/agent-notebook.md).
  s.train.workers = 2;
  // Not in the paper: the action scores also see where each direction lies among the others,
  // for "take the leftmost way" (agent/model/candidate_arrangement.h). First moves right when the
  // answer tells neighbours apart by side: 57-69 % -> 71-80 %, and 35-41 % -> 76-82 % after
  // "turn around"; NDH progress best 3.62 / 3.65 m (seeds 1 / 2) against 3.65 / 3.04
  // (docs/results/agent-notebook.md "Tuning, round 4").
  s.train.model.candidate_context = true;
  return s;
}

agent::VisionTrainConfig demoVision() {
  agent::VisionTrainConfig c;
  // Views shifted by up to 6 % of their size: chosen on val_unseen, where the agent selected
  // higher in 4 of 4 paired runs (two CNN seeds; docs/results/README.md "2026-12-25 (afternoon)").
  c.shift_fraction = 0.06;
  return c;
}

}  // namespace emnav::tools
