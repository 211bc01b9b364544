# core/plugin: see docs/architecture.md
