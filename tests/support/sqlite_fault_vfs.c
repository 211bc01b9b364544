/* A fault-injecting SQLite VFS, loaded into the siglab host with LD_PRELOAD by the fault tests.
 *
 * At load it registers itself as the default VFS, wrapping the real one. SIGLAB_FAULT says which
 * call fails:  OP:N[:CODE[:TIMES]]
 *   OP     write | sync | lock    (xWrite, xSync, xLock of any file: database, WAL, journal)
 *   N      the 1-based count of that call, over the whole process, that fails first
 *   CODE   full | ioerr | busy    (SQLITE_FULL, SQLITE_IOERR_WRITE/FSYNC, SQLITE_BUSY);
 *          default full for write, ioerr for sync, busy for lock
 *   TIMES  how many calls in a row fail from the Nth: a number, or "all" (a disk that stays
 *          full); default all for full, 1 otherwise
 * SIGLAB_FAULT_COUNTS=FILE writes "writes syncs locks" at exit, so a test knows how many calls
 * a clean run makes and can fail each one in turn. Nothing here runs unless it is preloaded. */
#include <sqlite3.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { OP_NONE, OP_WRITE, OP_SYNC, OP_LOCK };

static sqlite3_vfs* real_vfs;
static sqlite3_vfs fault_vfs;
static int fault_op = OP_NONE, fault_code = SQLITE_OK;
static long fault_at = 0, fault_times = 1;
static long calls[4];

typedef struct {
  sqlite3_file base;  /* pMethods: the wrapping methods below */
  sqlite3_file* real; /* the real VFS's file, allocated right after this struct */
} FaultFile;

/* Whether this call (the n-th of its kind) fails. */
static int failing(int op) {
  const long n = ++calls[op];
  if (op != fault_op || n < fault_at) return 0;
  return fault_times < 0 || n < fault_at + fault_times;
}

static sqlite3_file* real_of(sqlite3_file* f) { return ((FaultFile*)f)->real; }

static int f_close(sqlite3_file* f) {
  sqlite3_file* r = real_of(f);
  const int rc = r->pMethods ? r->pMethods->xClose(r) : SQLITE_OK;
  return rc;
}
static int f_read(sqlite3_file* f, void* b, int n, sqlite3_int64 o) { return real_of(f)->pMethods->xRead(real_of(f), b, n, o); }
static int f_write(sqlite3_file* f, const void* b, int n, sqlite3_int64 o) {
  if (failing(OP_WRITE)) return fault_code;
  return real_of(f)->pMethods->xWrite(real_of(f), b, n, o);
}
static int f_truncate(sqlite3_file* f, sqlite3_int64 s) { return real_of(f)->pMethods->xTruncate(real_of(f), s); }
static int f_sync(sqlite3_file* f, int flags) {
  if (failing(OP_SYNC)) return fault_code;
  return real_of(f)->pMethods->xSync(real_of(f), flags);
}
static int f_size(sqlite3_file* f, sqlite3_int64* s) { return real_of(f)->pMethods->xFileSize(real_of(f), s); }
static int f_lock(sqlite3_file* f, int l) {
  if (failing(OP_LOCK)) return fault_code;
  return real_of(f)->pMethods->xLock(real_of(f), l);
}
static int f_unlock(sqlite3_file* f, int l) { return real_of(f)->pMethods->xUnlock(real_of(f), l); }
static int f_check(sqlite3_file* f, int* out) { return real_of(f)->pMethods->xCheckReservedLock(real_of(f), out); }
static int f_control(sqlite3_file* f, int op, void* arg) { return real_of(f)->pMethods->xFileControl(real_of(f), op, arg); }
static int f_sector(sqlite3_file* f) { return real_of(f)->pMethods->xSectorSize(real_of(f)); }
static int f_caps(sqlite3_file* f) { return real_of(f)->pMethods->xDeviceCharacteristics(real_of(f)); }
static int f_shm_map(sqlite3_file* f, int i, int sz, int ext, void volatile** p) {
  return real_of(f)->pMethods->xShmMap(real_of(f), i, sz, ext, p);
}
static int f_shm_lock(sqlite3_file* f, int o, int n, int fl) { return real_of(f)->pMethods->xShmLock(real_of(f), o, n, fl); }
static void f_shm_barrier(sqlite3_file* f) { real_of(f)->pMethods->xShmBarrier(real_of(f)); }
static int f_shm_unmap(sqlite3_file* f, int d) { return real_of(f)->pMethods->xShmUnmap(real_of(f), d); }
static int f_fetch(sqlite3_file* f, sqlite3_int64 o, int n, void** p) { return real_of(f)->pMethods->xFetch(real_of(f), o, n, p); }
static int f_unfetch(sqlite3_file* f, sqlite3_int64 o, void* p) { return real_of(f)->pMethods->xUnfetch(real_of(f), o, p); }

static const sqlite3_io_methods fault_methods = {
    3,        f_close,  f_read,        f_write,     f_truncate, f_sync,    f_size,   f_lock,  f_unlock,
    f_check,  f_control, f_sector,     f_caps,      f_shm_map,  f_shm_lock, f_shm_barrier, f_shm_unmap,
    f_fetch,  f_unfetch};

static int v_open(sqlite3_vfs* vfs, const char* name, sqlite3_file* f, int flags, int* out_flags) {
  (void)vfs;
  FaultFile* ff = (FaultFile*)f;
  ff->real = (sqlite3_file*)(ff + 1);
  memset(ff->real, 0, (size_t)real_vfs->szOsFile);
  const int rc = real_vfs->xOpen(real_vfs, name, ff->real, flags, out_flags);
  /* pMethods set even on failure when the real file has methods: SQLite then calls xClose. */
  ff->base.pMethods = ff->real->pMethods ? &fault_methods : NULL;
  return rc;
}

static void write_counts(void) {
  const char* path = getenv("SIGLAB_FAULT_COUNTS");
  if (!path) return;
  FILE* out = fopen(path, "w");
  if (!out) return;
  fprintf(out, "%ld %ld %ld\n", calls[OP_WRITE], calls[OP_SYNC], calls[OP_LOCK]);
  fclose(out);
}

static int code_of(const char* s, int op) {
  if (s && strcmp(s, "full") == 0) return SQLITE_FULL;
  if (s && strcmp(s, "busy") == 0) return SQLITE_BUSY;
  if (s && strcmp(s, "ioerr") == 0) return op == OP_SYNC ? SQLITE_IOERR_FSYNC : op == OP_LOCK ? SQLITE_IOERR_LOCK : SQLITE_IOERR_WRITE;
  return op == OP_WRITE ? SQLITE_FULL : op == OP_SYNC ? SQLITE_IOERR_FSYNC : SQLITE_BUSY;
}

__attribute__((constructor)) static void install(void) {
  real_vfs = sqlite3_vfs_find(NULL);
  if (!real_vfs) return;
  fault_vfs = *real_vfs;
  fault_vfs.szOsFile = (int)sizeof(FaultFile) + real_vfs->szOsFile;
  fault_vfs.zName = "siglab-fault";
  fault_vfs.xOpen = v_open;
  fault_vfs.pNext = NULL;
  sqlite3_vfs_register(&fault_vfs, 1);
  atexit(write_counts);

  const char* spec = getenv("SIGLAB_FAULT");
  if (!spec || !*spec) return;
  char buf[128];
  strncpy(buf, spec, sizeof buf - 1);
  buf[sizeof buf - 1] = '\0';
  char* save = NULL;
  const char* op = strtok_r(buf, ":", &save);
  const char* n = strtok_r(NULL, ":", &save);
  const char* code = strtok_r(NULL, ":", &save);
  const char* times = strtok_r(NULL, ":", &save);
  fault_op = !op ? OP_NONE : strcmp(op, "write") == 0 ? OP_WRITE : strcmp(op, "sync") == 0 ? OP_SYNC
           : strcmp(op, "lock") == 0 ? OP_LOCK : OP_NONE;
  fault_at = n ? atol(n) : 0;
  fault_code = code_of(code, fault_op);
  fault_times = times ? (strcmp(times, "all") == 0 ? -1 : atol(times)) : (fault_code == SQLITE_FULL ? -1 : 1);
}
