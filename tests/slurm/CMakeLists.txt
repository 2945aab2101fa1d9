# Tests against a real single-node Slurm started by deploy/slurm-local.sh (root and the Debian
# slurm-wlm and munge packages; skipped otherwise). They share one local cluster's name and
# CPUs, so no two run at once.
set(MENISCUS_SLURM_LOCAL ${PROJECT_SOURCE_DIR}/deploy/slurm-local.sh)

add_test(NAME slurm_local_smoke
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/local_slurm_smoke.sh ${MENISCUS_SLURM_LOCAL})
set_tests_properties(slurm_local_smoke PROPERTIES
  LABELS slurm TIMEOUT 120 RESOURCE_LOCK slurm SKIP_RETURN_CODE 77)
