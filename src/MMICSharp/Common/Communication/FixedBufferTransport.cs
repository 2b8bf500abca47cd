using Thrift.Transport;

namespace MMICSharp.Common.Communication;

/// <summary>
/// A buffered transport with read and write buffers of one fixed size, wire-identical to
/// <see cref="TBufferedTransport"/> (MOSIM peers see the same unframed bytes).
/// </summary>
/// <remarks>
/// ApacheThrift 0.25's <see cref="TBufferedTransport"/> shrinks its buffers to 2 KiB after the first flush (its memory
/// buffer's <c>SetLength(0)</c> drops the capacity), so a full-body DoStep of about 4 KiB goes out as three socket writes
/// and is read in 2 KiB pieces. This transport keeps its buffers, so a message up to the buffer size is one write and
/// usually one read.
/// </remarks>
public sealed class FixedBufferTransport : TLayeredTransport
{
    private readonly byte[] _readBuffer;
    private readonly byte[] _writeBuffer;
    private int _readPosition;
    private int _readLength;
    private int _writeLength;
    private bool _disposed;

    /// <summary>Wraps <paramref name="transport"/> (usually a socket transport).</summary>
    /// <param name="transport">The transport that does the I/O.</param>
    /// <param name="bufferSize">Bytes per buffer; defaults to <see cref="ThriftConnection.BufferSize"/> (64 KiB).</param>
    public FixedBufferTransport(TTransport transport, int bufferSize = ThriftConnection.BufferSize)
        : base(transport)
    {
        ArgumentOutOfRangeException.ThrowIfLessThan(bufferSize, 64);
        _readBuffer = new byte[bufferSize];
        _writeBuffer = new byte[bufferSize];
    }

    /// <inheritdoc/>
    public override bool IsOpen => !_disposed && InnerTransport.IsOpen;

    /// <inheritdoc/>
    public override Task OpenAsync(CancellationToken cancellationToken = default) => InnerTransport.OpenAsync(cancellationToken);

    /// <inheritdoc/>
    public override void Close() => InnerTransport.Close();

    /// <inheritdoc/>
    public override async ValueTask<int> ReadAsync(byte[] buffer, int offset, int length, CancellationToken cancellationToken)
    {
        ObjectDisposedException.ThrowIf(_disposed, this);
        if (_readPosition == _readLength)
        {
            if (length >= _readBuffer.Length)
            {
                // A large read gains nothing from the buffer; read straight into the caller's array.
                return await InnerTransport.ReadAsync(buffer, offset, length, cancellationToken).ConfigureAwait(false);
            }

            _readPosition = 0;
            _readLength = await InnerTransport.ReadAsync(_readBuffer, 0, _readBuffer.Length, cancellationToken).ConfigureAwait(false);
            if (_readLength <= 0)
            {
                _readLength = 0;
                return 0;
            }
        }

        var count = Math.Min(length, _readLength - _readPosition);
        Buffer.BlockCopy(_readBuffer, _readPosition, buffer, offset, count);
        _readPosition += count;
        return count;
    }

    /// <inheritdoc/>
    public override async Task WriteAsync(byte[] buffer, int offset, int length, CancellationToken cancellationToken)
    {
        ObjectDisposedException.ThrowIf(_disposed, this);
        if (_writeLength + length > _writeBuffer.Length)
        {
            await WriteBufferedAsync(cancellationToken).ConfigureAwait(false);
            if (length >= _writeBuffer.Length)
            {
                await InnerTransport.WriteAsync(buffer, offset, length, cancellationToken).ConfigureAwait(false);
                return;
            }
        }

        Buffer.BlockCopy(buffer, offset, _writeBuffer, _writeLength, length);
        _writeLength += length;
    }

    /// <inheritdoc/>
    public override async Task FlushAsync(CancellationToken cancellationToken)
    {
        ObjectDisposedException.ThrowIf(_disposed, this);
        await WriteBufferedAsync(cancellationToken).ConfigureAwait(false);
        await InnerTransport.FlushAsync(cancellationToken).ConfigureAwait(false);
    }

    private async Task WriteBufferedAsync(CancellationToken cancellationToken)
    {
        if (_writeLength > 0)
        {
            var length = _writeLength;
            _writeLength = 0;
            await InnerTransport.WriteAsync(_writeBuffer, 0, length, cancellationToken).ConfigureAwait(false);
        }
    }

    /// <inheritdoc/>
    protected override void Dispose(bool disposing)
    {
        if (!_disposed && disposing)
        {
            InnerTransport.Dispose();
        }

        _disposed = true;
    }
}
