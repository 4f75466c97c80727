"""Hands (OPEN/CLOSE), CENTER, STOP, AFFIX/UNFIX, and the frame and device operands they take."""

from __future__ import annotations

from typing import TYPE_CHECKING

from robolang.al import nodes as n
from robolang.al.check.dims import a_kind, err_t
from robolang.al.check.dispatch import handles
from robolang.al.check.names import element, unknown
from robolang.al.check.symbols import DeviceSym
from robolang.checking import VarSym
from robolang.ir import nodes as ir, types as t
from robolang.units import LENGTH

if TYPE_CHECKING:
    from robolang.al.check.checker import Checker


def _device(
    chk: Checker, expr: n.Expr, kinds: tuple[str, ...], what: str, hint: str, as_arm: bool = False
) -> ir.Device | None:
    """The device named by ``expr``; ``as_arm`` maps a hand to its arm (CENTER bhand = CENTER barm)."""
    if isinstance(expr, n.Name):
        sym = chk.lookup(expr.name.lower())
        if isinstance(sym, DeviceSym) and sym.info.kind in kinds:
            if as_arm:
                return ir.Device(sym.info.arm, "arm", t.FRAME, expr.span)
            return ir.Device(sym.info.name, sym.info.kind, sym.info.type, expr.span)
    devices = " or ".join("an arm" if k == "arm" else "a hand" for k in kinds)
    chk.error("E415", f"{what} needs {devices}, such as {hint}", expr.span)
    return None


@handles(n.Hand)
def _stmt_hand(chk: Checker, stmt: n.Hand) -> list[ir.Stmt]:
    hand = _device(chk, stmt.hand, ("hand",), f"{stmt.op}", "bhand")
    width = chk.expect_scalar(stmt.width, LENGTH, f"{stmt.op} … TO") if stmt.width is not None else None
    if hand is None:
        return []
    return [ir.Hand(stmt.op.lower(), hand, width, span=stmt.span)]


@handles(n.Center)
def _stmt_center(chk: Checker, stmt: n.Center) -> list[ir.Stmt]:
    arm = _device(chk, stmt.device, ("arm", "hand"), "CENTER", "barm", as_arm=True)
    return [] if arm is None else [ir.Center(arm, stmt.span)]


@handles(n.Stop)
def _stmt_stop(chk: Checker, stmt: n.Stop) -> list[ir.Stmt]:
    if stmt.device is None:
        return [ir.Stop(None, stmt.span)]
    arm = _device(chk, stmt.device, ("arm", "hand"), "STOP", "barm", as_arm=True)
    return [] if arm is None else [ir.Stop(arm, stmt.span)]


def frame_var(
    chk: Checker, expr: n.Expr, what: str, allow_arm: bool
) -> ir.Var | ir.Element | ir.Device | None:
    """A FRAME variable (or element of a FRAME array), or an arm when ``allow_arm``.

    Only FRAMEs are located things that can be moved and affixed; a TRANS is a relation.
    """
    if isinstance(expr, n.Index):
        sym = chk.lookup(expr.name.lower())
        if (
            isinstance(sym, VarSym)
            and isinstance(sym.type, t.ArrayType)
            and isinstance(sym.type.element, t.FrameType)
        ):
            return element(chk, sym, expr)
    if isinstance(expr, n.Name):
        return _named_frame(chk, expr, what, allow_arm)
    chk.error("E416", f"{what} needs a FRAME variable{' or an arm' if allow_arm else ''}", expr.span)
    return None


def _named_frame(chk: Checker, expr: n.Name, what: str, allow_arm: bool) -> ir.Var | ir.Device | None:
    sym = chk.lookup(expr.name.lower())
    if isinstance(sym, VarSym) and isinstance(sym.type, t.FrameType):
        return sym.ref(expr.span)
    if isinstance(sym, VarSym) and isinstance(sym.type, t.TransType):
        chk.error(
            "E416",
            f"{what}: '{expr.name}' is a TRANS, a relation; only a FRAME can be moved or affixed",
            expr.span,
            hint=f"declare it FRAME {expr.name}",
        )
        return None
    if isinstance(sym, DeviceSym) and sym.info.kind == "arm":
        if allow_arm:
            return ir.Device(sym.info.name, "arm", t.FRAME, expr.span)
        chk.error(
            "E416",
            f"{what}: an arm cannot be affixed to something; affix objects to the arm",
            expr.span,
            hint=f"AFFIX object TO {sym.info.name}",
        )
        return None
    if sym is None:
        unknown(chk, expr.name, expr.span, "frame")
        return None
    chk.error("E416", f"{what} needs a FRAME variable{' or an arm' if allow_arm else ''}", expr.span)
    return None


@handles(n.Affix)
def _stmt_affix(chk: Checker, stmt: n.Affix) -> list[ir.Stmt]:
    child = frame_var(chk, stmt.child, "AFFIX", allow_arm=False)
    parent = frame_var(chk, stmt.parent, "AFFIX … TO", allow_arm=True)
    if isinstance(child, ir.Var) and isinstance(parent, ir.Var) and child.uid == parent.uid:
        chk.error("E418", f"'{child.name}' cannot be affixed to itself", stmt.span)
        return []
    at = None
    if stmt.at is not None:
        at = chk.expr(stmt.at)
        if not err_t(at.type) and not t.is_pose(at.type):
            chk.error("E304", f"AT needs a TRANS (or FRAME), not {a_kind(at.type)}", stmt.at.span)
    if stmt.mode is None:
        chk.warn(
            "W301",
            "AFFIX without RIGIDLY or NONRIGIDLY: NONRIGIDLY is assumed",
            stmt.span,
            hint="say which you mean; the historical default is uncertain",
        )
    if not isinstance(child, ir.Var | ir.Element) or parent is None:
        return []
    return [ir.Affix(child, parent, at, stmt.mode == "RIGIDLY", stmt.span)]


@handles(n.Unfix)
def _stmt_unfix(chk: Checker, stmt: n.Unfix) -> list[ir.Stmt]:
    child = frame_var(chk, stmt.child, "UNFIX", allow_arm=False)
    parent = frame_var(chk, stmt.parent, "UNFIX … FROM", allow_arm=True)
    if not isinstance(child, ir.Var | ir.Element) or parent is None:
        return []
    return [ir.Unfix(child, parent, stmt.span)]
