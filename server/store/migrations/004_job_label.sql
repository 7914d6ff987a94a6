-- 004: an optional label a person gives a job at submission ("fig4 at 10 ft, try 3"), shown in
-- lists and used to filter them. Not part of the case, so not of its hash.
ALTER TABLE jobs ADD COLUMN label TEXT;
CREATE INDEX jobs_by_label ON jobs (label, id) WHERE label IS NOT NULL;
