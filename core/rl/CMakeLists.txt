# core/rl: see docs/architecture.md
