# docker.k8s_job: scripts/check-k8s-job, the offline check of
# docker/k8s/experiment-job.yaml (there is no cluster here), passes the
# repository's Job and reports each defect it exists for (python3 with
# PyYAML). The image and the Slurm cluster have long end-to-end scripts
# instead, not run by ctest: scripts/test-docker, scripts/test-cluster.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(WARNING "python3 not found: docker.k8s_job is not registered")
  return()
endif()

add_test(NAME docker.k8s_job
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_k8s_job_test.py)
set_tests_properties(docker.k8s_job PROPERTIES LABELS unit TIMEOUT 60)
