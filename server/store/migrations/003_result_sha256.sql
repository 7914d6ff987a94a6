-- 003: each result's SHA-256, recorded when its file is written and checked on every read, so a
-- damaged or missing file is never served as a result. NULL for results stored before this.
ALTER TABLE results ADD COLUMN sha256 TEXT;
