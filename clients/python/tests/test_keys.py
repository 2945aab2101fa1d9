"""CURVE key files (the zcert text of KEYS.md) and where the client takes them from."""

from __future__ import annotations

from pathlib import Path

import pytest
import zmq

import meniscus
from meniscus.keys import client_keys, read_key_file


def write_pair(folder: Path, name: str) -> tuple[str, str]:
    """NAME.key and NAME.pub as `meniscus keys new` writes them; returns (public, secret)."""
    public, secret = (k.decode() for k in zmq.curve_keypair())
    folder.mkdir(parents=True, exist_ok=True)
    common = f'metadata\n    name = "{name}"\ncurve\n    public-key = "{public}"\n'
    (folder / f"{name}.key").write_text(
        f"# Meniscus CURVE key pair of {name}. Keep it private.\n{common}"
        f'    secret-key = "{secret}"\n')
    (folder / f"{name}.pub").write_text(f"# Meniscus CURVE public key of {name}.\n{common}")
    return public, secret


def test_key_files_are_read(tmp_path: Path) -> None:
    public, secret = write_pair(tmp_path, "alice")
    server_public, _ = write_pair(tmp_path, "server")
    pair = read_key_file(tmp_path / "alice.key")
    assert (pair.name, pair.public_key, pair.secret_key) == ("alice", public, secret)
    assert read_key_file(tmp_path / "alice.pub").secret_key == ""
    keys = client_keys(tmp_path / "alice.key", tmp_path / "server.pub")
    assert keys is not None and keys.server_public_key == server_public
    with pytest.raises(meniscus.InputError) as raised:
        client_keys(tmp_path / "alice.pub", tmp_path / "server.pub")
    assert raised.value.field == "key"  # a .pub has no secret key
    (tmp_path / "broken.pub").write_text('curve\n    public-key = "short"\n')
    with pytest.raises(meniscus.InputError) as raised:
        client_keys(tmp_path / "alice.key", tmp_path / "broken.pub")
    assert raised.value.field == "server_key"


def test_keys_default_to_the_environment(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    write_pair(tmp_path, "bob")
    write_pair(tmp_path, "server")
    monkeypatch.delenv("MENISCUS_KEY", raising=False)
    monkeypatch.delenv("MENISCUS_SERVER_KEY", raising=False)
    assert client_keys(None, None) is None  # plain text, as on loopback
    monkeypatch.setenv("MENISCUS_KEY", str(tmp_path / "bob.key"))
    with pytest.raises(meniscus.InputError) as raised:
        meniscus.Client()
    assert raised.value.field == "server_key"
    monkeypatch.setenv("MENISCUS_SERVER_KEY", str(tmp_path / "server.pub"))
    keys = client_keys(None, None)
    assert keys is not None and keys.own.name == "bob"
    meniscus.Client().close()


def test_half_a_key_pair_is_refused(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("MENISCUS_SERVER_KEY", raising=False)
    with pytest.raises(meniscus.InputError) as raised:
        meniscus.Client(key=tmp_path / "me.key", server_key=None)
    assert raised.value.field == "server_key"
    with pytest.raises(meniscus.InputError) as raised:
        meniscus.Client(key=tmp_path / "me.key", server_key=tmp_path / "server.pub")
    assert raised.value.field == "key"
