"""felis.ConfigError: what `felis validate` refuses, at the line and column of the problem."""

import subprocess

import pytest

import felis


def misspelt_walk(tmp_path, root):
    """configs/walk.yaml with `period:` under controller.cpg misspelt; its own paths absolute."""
    text = (root / "configs" / "walk.yaml").read_text()
    text = text.replace("model: models/", "model: " + str(root / "configs/models") + "/")
    text = text.replace("params/optimized.yaml", str(root / "configs/params/optimized.yaml"))
    lines = text.splitlines()
    index = next(i for i, line in enumerate(lines) if line.strip().startswith("period:"))
    column = lines[index].index("period:") + 1
    lines[index] = lines[index].replace("period:", "perod:")
    path = tmp_path / "walk_typo.yaml"
    path.write_text("\n".join(lines) + "\n")
    return path, index + 1, column


def test_config_error_carries_line_and_column(tmp_path, root, felis_bin):
    path, line, column = misspelt_walk(tmp_path, root)
    with pytest.raises(felis.ConfigError) as caught:
        felis.load(path)
    error = caught.value
    assert (error.file, error.line, error.column) == (str(path), line, column)
    assert "perod" in error.message
    assert str(error) == f"{path}:{line}:{column}: error: {error.message}"
    # The same error as the command line's, which exits 2.
    cli = subprocess.run([str(felis_bin), "validate", str(path)], capture_output=True, text=True)
    assert cli.returncode == 2
    assert str(error) in cli.stderr
    with pytest.raises(felis.ConfigError):
        felis.run(path)


def test_bad_override_is_a_config_error(walk):
    with pytest.raises(felis.ConfigError) as caught:
        felis.load(walk, overrides={"durration": 2})
    assert "durration" in str(caught.value)


def test_config_error_is_constructible():
    error = felis.ConfigError("a.yaml", 3, 7, "unknown key")
    assert isinstance(error, ValueError)
    assert str(error) == "a.yaml:3:7: error: unknown key"
    assert str(felis.ConfigError("b.yaml", 0, 0, "cannot open")) == "b.yaml: error: cannot open"
