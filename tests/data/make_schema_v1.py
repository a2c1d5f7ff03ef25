#!/usr/bin/env python3
"""Writes schema_v1.sqlite: a database as ReachStim's schema version 1 left it, frozen for the migration
tests (tests/app/storage/tst_storage_schema.cpp).

Version 1 and version 2 were released in the same commit, so no commit of the program writes a version-1
file. This script takes migration 1 from the git history of the schema instead: it reads
app/storage/schema.cpp at COMMIT (default 98eee1a, where both migrations first appear), picks the string
literals of kMigration1 and of the schema_migrations table, and runs them with Python's sqlite3 in WAL mode,
as that program did. Then it adds the rows the test expects (listed in tests/data/README.md).

    python3 tests/data/make_schema_v1.py [COMMIT] > /dev/null   # from the repository root

Run it only to re-make the file; the committed file is the frozen one.
"""
import os
import re
import sqlite3
import subprocess
import sys

COMMIT = sys.argv[1] if len(sys.argv) > 1 else "98eee1a"
OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "schema_v1.sqlite")

source = subprocess.run(["git", "show", f"{COMMIT}:app/storage/schema.cpp"], check=True,
                        capture_output=True, text=True).stdout


def literal_groups(text):
    """C++ string literals, adjacent ones joined, in order."""
    groups, current = [], None
    for token in re.finditer(r'"((?:[^"\\]|\\.)*)"|([,{}();])', text):
        if token.group(1) is not None:
            current = (current or "") + token.group(1).encode().decode("unicode_escape")
        elif current is not None:
            groups.append(current)
            current = None
    return groups


migration1 = source[source.index("const Migration kMigration1{"):source.index("const Migration kMigration2{")]
description, *statements = literal_groups(migration1)
migrations_table = next(g for g in literal_groups(source) if g.startswith("CREATE TABLE schema_migrations"))

if os.path.exists(OUT):
    os.remove(OUT)
db = sqlite3.connect(OUT, isolation_level=None)
db.execute("PRAGMA journal_mode = WAL")
db.execute("BEGIN")
db.execute(migrations_table)
for statement in statements:
    db.execute(statement)
db.execute("INSERT INTO schema_migrations VALUES (1, ?, '2026-01-05T09:00:00.000Z')", (description,))
db.execute("COMMIT")

db.execute("BEGIN")
db.execute("INSERT INTO patients VALUES (1, 'P-V1', 'frozen', '2026-01-05T09:00:00.000Z')")
db.execute("INSERT INTO sessions VALUES (1, 1, '2026-01-05', 'T. Herapist', 'exo A', 'electrodes B')")
db.execute("INSERT INTO calibrations VALUES (1, 1, 'setup', 1, 1, '{\"rms_m\":0.0125}', "
           "'2026-01-05T09:05:00.000Z')")
# Trial 1: completed, 50 samples (theta_u = 0.01 k, no reference on theta_f), 2 events, 1 movement.
db.execute("INSERT INTO trials VALUES (1, 1, 'P-V1', 1, 'drinking', '2026-01-05T09:10:00.000Z', "
           "'2026-01-05T09:10:02.000Z', 0, 'completed', 1.96)")
for k in range(50):
    db.execute("INSERT INTO samples VALUES (1, ?, ?, ?, -0.5, 1.0, 0.2, 0.1, NULL, 1.5, 2.0, 0.0, 0.5, "
               "1, 0, 0, 0.3, -0.1, 0.7, 1, 0, 0, 2)", (k, k * 0.04, k * 0.01))
db.execute("INSERT INTO events VALUES (1, 0, 0.04, 'info', 'trial started')")
db.execute("INSERT INTO events VALUES (1, 1, 1.2, 'brake_slip', 'phi_u drifted')")
db.execute("INSERT INTO movements VALUES (1, 0, 'object', 0.04, 1.96, 1.5, 0.3, 0.1, -0.2, 0.31, 0.09, "
           "-0.17, 0.29, 0.11, -0.18, 1, 1, 2, 'reached')")
# Trial 2: its process was killed (still running); 10 samples.
db.execute("INSERT INTO trials VALUES (2, 1, 'P-V1', 2, 'drinking', '2026-01-05T09:20:00.000Z', NULL, 1, "
           "'interrupted', NULL)")
for k in range(10):
    db.execute("INSERT INTO samples (trial_id, seq, time_s, theta_u) VALUES (2, ?, ?, 0.25)", (k, k * 0.04))
db.execute("COMMIT")
db.close()  # the last connection checkpoints and removes the -wal file
print(OUT)
