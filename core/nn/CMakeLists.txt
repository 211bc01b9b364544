# core/nn: see docs/architecture.md
