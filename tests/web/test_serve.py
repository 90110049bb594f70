"""`dialoguestl serve` says where the page is only once the page answers."""

import subprocess
import sys
import urllib.request

from tests.web.conftest import free_port


def test_the_url_is_printed_when_the_port_answers(tmp_path):
    port = free_port()
    server = subprocess.Popen([sys.executable, "-m", "dialoguestl", "serve", "--port", str(port), "--db",
                               str(tmp_path / "s.sqlite3")], stderr=subprocess.PIPE, text=True)
    try:
        lines = []
        for line in server.stderr:
            lines.append(line)
            if "DialogueSTL on http" in line:
                break
        assert lines[-1].strip() == f"DialogueSTL on http://127.0.0.1:{port}/", lines
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/api/world", timeout=5) as response:
            assert response.status == 200  # at once: no waiting, no retry
    finally:
        server.terminate()
        server.wait(10)
