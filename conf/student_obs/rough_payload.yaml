# @package _global_
# The perceptive student of a payload teacher (conf/experiment/teacher_rough_payload*.yaml, issue #25): rough.yaml's
# groups with the payload's noisy estimate (seed 004 section 6.2) read by the student and, as in the teacher's
# training, by the teacher; the decoder also reconstructs the true payload.
#   distill teacher=<payload fine-tune>/model_50.pt student_obs=rough_payload
defaults:
  - rough
  - _self_
observations:
  policy:
    terms:
      payload_estimate: {params: {noise_fraction: 0.1}}
  teacher:   # the teacher's own term and noise (its layout must match the teacher's policy group); with the
    # same params both groups share one term instance, so teacher and student read the same estimate
    terms:
      payload_estimate: {params: {noise_fraction: 0.1}}
  reconstruction:
    terms:
      payload_params: {}
