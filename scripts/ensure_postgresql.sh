#!/usr/bin/env bash
# The PostgreSQL 15 server binaries the tuner's RDB test starts (tests/support/postgres.py): Debian's
# postgresql-15 package. Installed with apt-get when missing and running as root (as CI does); otherwise says
# what to install. Only the binaries are used: the test runs its own throw-away server, not the system one.
set -euo pipefail
if [ -x /usr/lib/postgresql/15/bin/initdb ] && [ -x /usr/lib/postgresql/15/bin/pg_ctl ]; then
  exit 0
fi
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
  echo "ensure_postgresql: installing postgresql-15 (apt-get)" >&2
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends postgresql-15 >/dev/null
  # the package's own cluster is not needed by the tests; do not leave it running
  if command -v pg_ctlcluster >/dev/null; then pg_ctlcluster 15 main stop 2>/dev/null || true; fi
  exit 0
fi
echo "ensure_postgresql: PostgreSQL 15 is missing; install it (Debian/Ubuntu: sudo apt-get install postgresql-15)" \
     "or the tuner's PostgreSQL test fails" >&2
