"""Unit tests of scripts/check-k8s-job: the repository's Indexed Job passes,
and each defect the checker exists for is reported as that defect."""

import copy
import importlib.machinery
import importlib.util
import pathlib
import sys
import unittest

import yaml

ROOT = pathlib.Path(__file__).resolve().parents[2]
loader = importlib.machinery.SourceFileLoader("check_k8s_job", str(ROOT / "scripts/check-k8s-job"))
spec = importlib.util.spec_from_loader("check_k8s_job", loader)
checker = importlib.util.module_from_spec(spec)
loader.exec_module(checker)


def manifest():
    text = (ROOT / "docker/k8s/experiment-job.yaml").read_text()
    return [d for d in yaml.safe_load_all(text) if d is not None]


def find(documents, kind):
    return next(d for d in documents if d["kind"] == kind)


def container(documents):
    return find(documents, "Job")["spec"]["template"]["spec"]["containers"][0]


def env(documents, name):
    return next(v for v in container(documents)["env"] if v["name"] == name)


class CheckK8sJobTest(unittest.TestCase):
    def problems_after(self, change):
        documents = copy.deepcopy(manifest())
        change(documents)
        return checker.check(documents)

    def assert_reported(self, change, text):
        problems = self.problems_after(change)
        self.assertTrue(any(text in p for p in problems), f"{text!r} not in {problems}")

    def test_the_repository_job_passes(self):
        self.assertEqual(checker.check(manifest()), [])

    def test_a_job_that_is_not_indexed(self):
        self.assert_reported(lambda d: find(d, "Job")["spec"].pop("completionMode"),
                             "must be Indexed")

    def test_a_misspelt_field(self):
        def misspell(d):
            spec = find(d, "Job")["spec"]
            spec["paralelism"] = spec.pop("parallelism")
        self.assert_reported(misspell, "unknown field 'paralelism'")

    def test_a_pod_that_restarts_always(self):
        self.assert_reported(
            lambda d: find(d, "Job")["spec"]["template"]["spec"].update(restartPolicy="Always"),
            "Never or OnFailure")

    def test_a_shard_count_other_than_completions(self):
        self.assert_reported(lambda d: env(d, "SHARDS").update(value="3"),
                             "not completions (4)")

    def test_an_undefined_variable_stays_literal(self):
        self.assert_reported(lambda d: container(d)["env"].remove(env(d, "SHARDS")),
                             "$(SHARDS) is not in env")

    def test_the_shard_comes_from_the_completion_index(self):
        def fixed_shard(d):
            args = container(d)["args"]
            args[args.index("--shard") + 1] = "0"
        self.assert_reported(fixed_shard, "--shard must be $(JOB_COMPLETION_INDEX)")

    def test_the_plan_must_be_in_the_config_map(self):
        self.assert_reported(lambda d: find(d, "ConfigMap").update(data={"other.json": "{}"}),
                             "not a key of a mounted ConfigMap")

    def test_bundles_must_go_to_the_claim(self):
        def elsewhere(d):
            args = container(d)["args"]
            args[args.index("--out") + 1] = "/tmp/shard-$(JOB_COMPLETION_INDEX)"
        self.assert_reported(elsewhere, "not on a mounted PersistentVolumeClaim")

    def test_a_claim_not_in_the_file(self):
        def other_claim(d):
            for volume in find(d, "Job")["spec"]["template"]["spec"]["volumes"]:
                if "persistentVolumeClaim" in volume:
                    volume["persistentVolumeClaim"]["claimName"] = "elsewhere"
        self.assert_reported(other_claim, "PersistentVolumeClaim 'elsewhere' is not in the file")

    def test_fail_index_needs_a_limit_per_index(self):
        self.assert_reported(lambda d: find(d, "Job")["spec"].pop("backoffLimitPerIndex"),
                             "FailIndex needs backoffLimitPerIndex")

    def test_an_env_value_uses_a_variable_defined_after_it(self):
        def reorder(d):
            init = find(d, "Job")["spec"]["template"]["spec"]["initContainers"][0]
            init["env"].reverse()
        self.assert_reported(reorder, "is not defined before it")

    def test_a_claim_one_node_at_a_time(self):
        self.assert_reported(
            lambda d: find(d, "PersistentVolumeClaim")["spec"].update(accessModes=["ReadWriteOnce"]),
            "ReadWriteMany")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=1)
