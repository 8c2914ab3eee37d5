# eval stage: targets are added as the stage is built.
