# core/run: see docs/architecture.md
