# core/db: see docs/architecture.md
