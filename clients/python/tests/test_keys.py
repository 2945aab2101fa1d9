"""CURVE key files (the zcert text of KEYS.md) and where the client takes them from."""

from __future__ import annotations

import threading
from pathlib import Path

import pytest
import zmq

import meniscus
from meniscus.keys import client_keys, read_key_file
from meniscus.v1 import bus_pb2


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


def test_keys_authenticate_to_a_curve_router(tmp_path: Path,
                                             monkeypatch: pytest.MonkeyPatch) -> None:
    """The socket options against a bare CURVE ROUTER that answers Pings (no meniscusd needed)."""
    monkeypatch.delenv("MENISCUS_KEY", raising=False)
    monkeypatch.delenv("MENISCUS_SERVER_KEY", raising=False)
    write_pair(tmp_path, "alice")
    _, server_secret = write_pair(tmp_path, "server")
    context = zmq.Context()
    router = context.socket(zmq.ROUTER)
    router.curve_server = True
    router.curve_secretkey = server_secret.encode()
    port = router.bind_to_random_port("tcp://127.0.0.1")
    answered: list[str] = []
    done = threading.Event()

    def answer_pings() -> None:
        while not done.is_set():
            if not router.poll(50):
                continue
            routing_id, payload = router.recv_multipart()
            request = bus_pb2.Request.FromString(payload)
            answered.append(request.client)
            reply = bus_pb2.Reply(request_id=request.request_id)
            reply.pong.version = "curve-test"
            router.send_multipart([routing_id, reply.SerializeToString()])

    server = threading.Thread(target=answer_pings)
    server.start()
    try:
        with meniscus.Client(api=f"tcp://127.0.0.1:{port}", key=tmp_path / "alice.key",
                             server_key=tmp_path / "server.pub", timeout=2,
                             client_name="alice") as alice:
            assert alice.ping()["version"] == "curve-test"
        with meniscus.Client(api=f"tcp://127.0.0.1:{port}", timeout=0.3,
                             attempts=1) as stranger:
            with pytest.raises(meniscus.BusError):
                stranger.ping()  # plain text: the handshake fails, nothing arrives
    finally:
        done.set()
        server.join(timeout=10)
        router.close(0)
        context.term()
    assert answered == ["alice"]
