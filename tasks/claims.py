"""Exactly-once grid points across workers: a claims table beside the Optuna study, in the same database.

A worker runs a grid point only after inserting its row; the primary key makes the insert succeed for one
worker only, on SQLite and PostgreSQL alike (Optuna's own waiting-trial queue can hand the same trial to two
SQLite workers). A claim whose trial went stale (its worker was killed) is released, so the point is claimed
and run again; a claim that never got a trial is released after a grace period.
"""

from __future__ import annotations

import time

import sqlalchemy as sa

TABLE = "magman_grid_claims"


class Claims:
    """Claims of grid points (string keys) of one study."""

    def __init__(self, url: str, study: str) -> None:
        self.engine = sa.create_engine(url, pool_pre_ping=True)
        self.study = study
        meta = sa.MetaData()
        self.table = sa.Table(
            TABLE, meta,
            sa.Column("study", sa.String(512), primary_key=True),
            sa.Column("point", sa.String(512), primary_key=True),
            sa.Column("trial", sa.Integer, nullable=True),
            sa.Column("claimed_at", sa.Float, nullable=False),
        )
        meta.create_all(self.engine, checkfirst=True)

    def claim(self, point: str) -> bool:
        """True when this caller now holds ``point``."""
        try:
            with self.engine.begin() as conn:
                conn.execute(self.table.insert().values(study=self.study, point=point, trial=None,
                                                        claimed_at=time.time()))
            return True
        except sa.exc.IntegrityError:
            return False

    def attach(self, point: str, trial: int) -> None:
        """Record which trial runs the claimed point."""
        with self.engine.begin() as conn:
            conn.execute(self.table.update().where(self.table.c.study == self.study, self.table.c.point == point)
                         .values(trial=trial))

    def release(self, point: str) -> None:
        with self.engine.begin() as conn:
            conn.execute(self.table.delete().where(self.table.c.study == self.study, self.table.c.point == point))

    def release_trial(self, trial: int) -> None:
        """Release the point that ``trial`` was running (its worker died)."""
        with self.engine.begin() as conn:
            conn.execute(self.table.delete().where(self.table.c.study == self.study, self.table.c.trial == trial))

    def release_orphans(self, older_than_s: float) -> None:
        """Release claims that never got a trial within ``older_than_s`` seconds."""
        with self.engine.begin() as conn:
            conn.execute(self.table.delete().where(self.table.c.study == self.study, self.table.c.trial.is_(None),
                                                   self.table.c.claimed_at < time.time() - older_than_s))

    def held(self) -> set[str]:
        with self.engine.connect() as conn:
            rows = conn.execute(sa.select(self.table.c.point).where(self.table.c.study == self.study))
            return {r[0] for r in rows}
