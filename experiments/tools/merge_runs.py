# Merges per-run siglab databases (same schema version) into one new file: run ids renumbered,
# experiments and metric keys matched by name. A stand-in from before `siglab merge` (docs/database.md).
#   python3 experiments/tools/merge_runs.py OUT.db RUN1.db RUN2.db ...
import shutil, sqlite3, sys
out, first, rest = sys.argv[1], sys.argv[2], sys.argv[3:]
shutil.copy(first, out)
db = sqlite3.connect(out)
for path in rest:
    db.execute("ATTACH ? AS src", (path,))
    for (name,) in db.execute("SELECT name FROM src.experiments").fetchall():
        db.execute("INSERT OR IGNORE INTO experiments(name) VALUES (?)", (name,))
    for (name,) in db.execute("SELECT name FROM src.metric_keys").fetchall():
        db.execute("INSERT OR IGNORE INTO metric_keys(name) VALUES (?)", (name,))
    cols = [r[1] for r in db.execute("PRAGMA src.table_info(runs)")]
    for row in db.execute("SELECT * FROM src.runs").fetchall():
        r = dict(zip(cols, row))
        exp = db.execute("SELECT name FROM src.experiments WHERE experiment_id=?", (r["experiment_id"],)).fetchone()[0]
        r["experiment_id"] = db.execute("SELECT experiment_id FROM experiments WHERE name=?", (exp,)).fetchone()[0]
        old = r.pop("run_id")
        cur = db.execute(f"INSERT INTO runs({','.join(r)}) VALUES ({','.join('?'*len(r))})", list(r.values()))
        new = cur.lastrowid
        db.execute("INSERT INTO events(run_id,timestep,env_steps,kind,payload) SELECT ?,timestep,env_steps,kind,payload FROM src.events WHERE run_id=?", (new, old))
        db.execute("INSERT INTO episodes(run_id,timestep,env_steps,kind,return,length,success) SELECT ?,timestep,env_steps,kind,return,length,success FROM src.episodes WHERE run_id=?", (new, old))
        db.execute("INSERT INTO timings(run_id,timestep,phase,seconds) SELECT ?,timestep,phase,seconds FROM src.timings WHERE run_id=?", (new, old))
        db.execute("""INSERT INTO scalar_points(run_id,key_id,timestep,env_steps,value)
                      SELECT ?, k.key_id, p.timestep, p.env_steps, p.value FROM src.scalar_points p
                      JOIN src.metric_keys sk ON sk.key_id = p.key_id JOIN metric_keys k ON k.name = sk.name
                      WHERE p.run_id=?""", (new, old))
    db.commit()
    db.execute("DETACH src")
db.close()
