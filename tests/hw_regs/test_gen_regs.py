"""The generator refuses every description that would let the model and the
driver disagree, naming the register and field at fault, and accepts the
minimal consistent one."""
import os
import subprocess
import sys
import tempfile
import textwrap
import unittest

GEN = sys.argv.pop(1) if len(sys.argv) > 1 else "hw_regs/gen_regs.py"

BASE = """
[device]
name = "t"
title = "test"
window = 0x100
id_field = "R0.F"
[enums.Two]
doc = "two values"
values = ["A", "B"]
[enums.Three]
doc = "three values"
values = ["A", "B", "C"]
"""


def run(body):
    with tempfile.TemporaryDirectory() as d:
        p = os.path.join(d, "t.toml")
        with open(p, "w") as f:
            f.write(BASE + textwrap.dedent(body))
        r = subprocess.run([sys.executable, GEN, p, "--include-dir", d, "--doc", os.path.join(d, "t.md")],
                           capture_output=True, text=True)
        return r.returncode, r.stderr


def reg(offset, fields, access="RW"):
    return f"""
[[reg]]
name = "R{offset:X}"
offset = {offset}
access = "{access}"
doc = "r"
fields = [ {fields} ]
"""


class GenRegs(unittest.TestCase):
    def rejects(self, body, words):
        code, err = run(body)
        self.assertNotEqual(code, 0, "accepted an inconsistent description")
        for w in words:
            self.assertIn(w, err)

    def test_accepts_consistent_description(self):
        code, err = run(reg(0, '{ name = "F", lsb = 0, width = 1, reset = 1, enum = "Two", doc = "f" }'))
        self.assertEqual(code, 0, err)

    def test_rejects_overlapping_fields(self):
        self.rejects(reg(0, '{ name = "F", lsb = 0, width = 4, doc = "f" }, { name = "G", lsb = 3, width = 2, doc = "g" }'),
                     ["R0.G", "overlaps"])

    def test_rejects_field_outside_word(self):
        self.rejects(reg(0, '{ name = "F", lsb = 30, width = 4, doc = "f" }'), ["R0.F", "outside"])

    def test_rejects_reset_that_does_not_fit(self):
        self.rejects(reg(0, '{ name = "F", lsb = 0, width = 2, reset = 4, doc = "f" }'), ["R0.F", "reset value 4"])

    def test_rejects_enum_wider_than_field(self):
        self.rejects(reg(0, '{ name = "F", lsb = 0, width = 1, enum = "Three", doc = "f" }'), ["R0.F", "Three"])

    def test_rejects_misaligned_register(self):
        self.rejects(reg(2, '{ name = "F", lsb = 0, width = 1, doc = "f" }'), ["R2", "misaligned"])

    def test_rejects_register_outside_window(self):
        self.rejects(reg(0x100, '{ name = "F", lsb = 0, width = 1, doc = "f" }'), ["R100", "window"])

    def test_rejects_two_registers_at_one_offset(self):
        body = reg(4, '{ name = "F", lsb = 0, width = 1, doc = "f" }') + \
            reg(4, '{ name = "G", lsb = 0, width = 1, doc = "g" }').replace('name = "R4"', 'name = "S4"')
        self.rejects(body, ["S4", "already used by R4"])

    def test_rejects_unknown_access(self):
        self.rejects(reg(0, '{ name = "F", lsb = 0, width = 1, doc = "f" }', access="RX"), ["R0", "access RX"])

    def test_rejects_enum_reset_that_is_no_value_of_the_enum(self):
        self.rejects(reg(0, '{ name = "F", lsb = 0, width = 2, reset = 3, enum = "Three", doc = "f" }'),
                     ["R0.F", "not a value of enum Three"])

    def test_rejects_vb_writable_register_that_is_not_rw(self):
        self.rejects(reg(0, '{ name = "F", lsb = 0, width = 1, doc = "f" }', access="RO") + "vb = true\n",
                     ["R0", "vb = true needs access RW"])

    def test_rejects_field_without_lsb_naming_it(self):
        self.rejects(reg(0, '{ name = "F", width = 1, doc = "f" }'), ["R0.F", "has no 'lsb'"])

    def test_rejects_device_id_field_that_names_no_field(self):
        self.rejects(reg(0, '{ name = "G", lsb = 0, width = 1, doc = "g" }'), ["id_field", "R0.F names no register field"])

    def test_rejects_field_without_doc(self):
        self.rejects(reg(0, '{ name = "F", lsb = 0, width = 1 }'), ["R0.F", "has no 'doc'"])


if __name__ == "__main__":
    unittest.main()
