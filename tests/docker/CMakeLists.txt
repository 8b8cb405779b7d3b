# docker.k8s_job: scripts/check-k8s-job, the offline check of
# docker/k8s/experiment-job.yaml (there is no cluster here), passes the
# repository's Job and reports each defect it exists for (python3 with
# PyYAML). The image and the Slurm cluster have long end-to-end scripts
# instead, not run by ctest: scripts/test-docker, scripts/test-cluster.
#
# Debian's /usr/bin/python3 first: scripts/install-deps gives it PyYAML
# (python3-yaml), which another python3 earlier on PATH may not have.
find_program(HAMR_DEBIAN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(HAMR_DEBIAN_PYTHON3)
  set(k8s_job_python ${HAMR_DEBIAN_PYTHON3})
else()
  find_package(Python3 COMPONENTS Interpreter)
  if(NOT Python3_Interpreter_FOUND)
    message(WARNING "python3 not found: docker.k8s_job is not registered")
    return()
  endif()
  set(k8s_job_python ${Python3_EXECUTABLE})
endif()

add_test(NAME docker.k8s_job
  COMMAND ${k8s_job_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_k8s_job_test.py)
set_tests_properties(docker.k8s_job PROPERTIES LABELS unit TIMEOUT 60)
