# SPDX-License-Identifier: GPL-3.0-or-later
"""The beat/downbeat TCN (after Boeck & Davies, ISMIR 2019/2020) and its weights file.

Input: log filterbank frames (T x B) from choreoseg-features. The model itself appends the
positive first difference (spectral flux per band), standardises with fixed statistics,
then: a frame convolution, dilated residual convolutions (non-causal, ELU), and a 1x1 head
with two sigmoid outputs (beat, downbeat). audio/src/beat_activation.cpp computes the same.
"""
import struct

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

MAGIC = b'CSBTCN\x00\x01'
END = b'TCNEND\x00\x00'
VERSION = 1


class BeatTCN(nn.Module):
    def __init__(self, bands=64, channels=16, front_kernel=3, kernel=5,
                 dilations=(1, 2, 4, 8, 16, 32, 64), dropout=0.1):
        super().__init__()
        self.bands, self.channels = bands, channels
        self.front_kernel, self.kernel, self.dilations = front_kernel, kernel, tuple(dilations)
        self.register_buffer('mean', torch.zeros(2 * bands))
        self.register_buffer('std', torch.ones(2 * bands))
        self.front = nn.Conv1d(2 * bands, channels, front_kernel, padding=front_kernel // 2)
        self.layers = nn.ModuleList(
            nn.Conv1d(channels, channels, kernel, dilation=d, padding=d * (kernel // 2))
            for d in self.dilations)
        self.drop = nn.Dropout1d(dropout) if hasattr(nn, 'Dropout1d') else nn.Dropout2d(dropout)
        self.head = nn.Conv1d(channels, 2, 1)

    @staticmethod
    def with_flux(x):
        """x: (N, B, T) -> (N, 2B, T): the bands and their rectified increase over one frame."""
        d = torch.relu(x[:, :, 1:] - x[:, :, :-1])
        d = torch.cat([torch.zeros_like(x[:, :, :1]), d], dim=2)
        return torch.cat([x, d], dim=1)

    def forward(self, x):
        """x: (N, B, T) log filterbank -> logits (N, 2, T)."""
        z = (self.with_flux(x) - self.mean[None, :, None]) / self.std[None, :, None]
        h = F.elu(self.front(z))
        for conv in self.layers:
            h = h + self.drop(F.elu(conv(h)))
        return self.head(h)

    def save(self, path):
        """Little-endian: magic, int32 header, float32 tensors in a fixed order, end magic."""
        hdr = [VERSION, self.bands, self.channels, self.front_kernel, self.kernel,
               len(self.dilations)] + list(self.dilations)
        tensors = [self.mean, self.std, self.front.weight, self.front.bias]
        for conv in self.layers:
            tensors += [conv.weight, conv.bias]
        tensors += [self.head.weight, self.head.bias]
        with open(path, 'wb') as f:
            f.write(MAGIC)
            f.write(struct.pack('<%di' % len(hdr), *hdr))
            for t in tensors:
                f.write(t.detach().cpu().numpy().astype('<f4').tobytes())
            f.write(END)

    @staticmethod
    def load(path):
        with open(path, 'rb') as f:
            buf = f.read()
        assert buf[:8] == MAGIC and buf[-8:] == END, f'{path}: not a beat TCN weights file'
        version, bands, channels, fk, k, n = struct.unpack_from('<6i', buf, 8)
        assert version == VERSION
        dil = struct.unpack_from('<%di' % n, buf, 32)
        m = BeatTCN(bands, channels, fk, k, dil)
        off = 32 + 4 * n
        tensors = [m.mean, m.std, m.front.weight, m.front.bias]
        for conv in m.layers:
            tensors += [conv.weight, conv.bias]
        tensors += [m.head.weight, m.head.bias]
        with torch.no_grad():
            for t in tensors:
                cnt = t.numel()
                t.copy_(torch.from_numpy(np.frombuffer(buf, '<f4', cnt, off).copy()).view_as(t))
                off += 4 * cnt
        assert off == len(buf) - 8, f'{path}: size does not match its header'
        return m
