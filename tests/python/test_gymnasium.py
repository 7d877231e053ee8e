"""gymnasium's own check_env on every environment, when gymnasium is importable (it is not
packaged in Debian: the whole file is then skipped, and CTest reports it skipped)."""
import pytest

gym = pytest.importorskip("gymnasium")
from gymnasium.utils.env_checker import check_env  # noqa: E402

from gaitlab import envs  # noqa: E402


@pytest.mark.parametrize("env_id", list(envs.ENVIRONMENTS))
def test_gymnasium_check_env(env_id):
    env = gym.make(env_id).unwrapped
    assert isinstance(env, gym.Env)
    check_env(env, skip_render_check=True)
