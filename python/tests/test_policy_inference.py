"""The C++ PolicyRunner's two inferences of one model.pt (docs/ppo.md, "Inference"): the fused
network (the default) and the file's TorchScript agree on the same observations, with padding
rows in front as the env writes them. Needs no Python torch: the model comes from `sinav train`."""

import numpy as np
import pytest

import sinav
from test_model_parity import sinav_cli, train_tiny_model


def test_fused_and_torchscript_inference_agree(tmp_path):
    if not sinav.features().get("policy_runner"):
        pytest.skip("this module has no PolicyRunner (built without libtorch)")
    cli = sinav_cli("train")
    if cli is None:
        pytest.skip("no `sinav train` binary found")
    path = train_tiny_model(cli, str(tmp_path))
    assert path is not None
    fused = sinav._sinav.PolicyRunner(path)
    reference = sinav._sinav.PolicyRunner(path, inference="torchscript")
    assert (fused.inference, reference.inference) == ("fused", "torchscript")
    row = fused.info["row_size"]
    rng = np.random.default_rng(0)
    obs = rng.normal(size=(4, 9, row)).astype(np.float32)
    mask = np.ones((4, 9), dtype=np.float32)
    for b, padding in enumerate([0, 3, 8, 5]):
        mask[b, :padding] = 0.0
    got, want = fused.act(obs, mask), reference.act(obs, mask)
    assert np.abs(want).max() > 1e-3  # the actions say something
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-5)
    with pytest.raises(ValueError,
                       match=r"unknown policy inference 'onnx' \(valid: fused, torchscript\)"):
        sinav._sinav.PolicyRunner(path, inference="onnx")
