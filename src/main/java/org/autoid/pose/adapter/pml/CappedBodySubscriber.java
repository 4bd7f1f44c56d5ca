package org.autoid.pose.adapter.pml;

import java.io.ByteArrayOutputStream;
import java.net.http.HttpResponse.BodySubscriber;
import java.nio.ByteBuffer;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionStage;
import java.util.concurrent.Flow;

/**
 * Collects an HTTP body but cancels the stream as soon as it passes the cap, so a huge answer is
 * never held in memory (issue 4: oversized answers are cut with an error).
 */
final class CappedBodySubscriber implements BodySubscriber<byte[]> {
    private final long maxBytes;
    private final long declaredLength;
    private final String source;
    private final CompletableFuture<byte[]> result = new CompletableFuture<>();
    private final ByteArrayOutputStream buffer = new ByteArrayOutputStream();
    private Flow.Subscription subscription;

    CappedBodySubscriber(long maxBytes, long declaredLength, String source) {
        this.maxBytes = maxBytes;
        this.declaredLength = declaredLength;
        this.source = source;
    }

    @Override public CompletionStage<byte[]> getBody() { return result; }

    @Override
    public void onSubscribe(Flow.Subscription s) {
        subscription = s;
        if (declaredLength > maxBytes) {
            s.cancel();
            result.completeExceptionally(new PmlTooLargeException(source, maxBytes));
            return;
        }
        s.request(1);
    }

    @Override
    public void onNext(List<ByteBuffer> items) {
        if (result.isDone()) return;
        for (ByteBuffer b : items) {
            if (buffer.size() + (long) b.remaining() > maxBytes) {
                subscription.cancel();
                result.completeExceptionally(new PmlTooLargeException(source, maxBytes));
                return;
            }
            byte[] chunk = new byte[b.remaining()];
            b.get(chunk);
            buffer.writeBytes(chunk);
        }
        subscription.request(1);
    }

    @Override public void onError(Throwable t) { result.completeExceptionally(t); }

    @Override public void onComplete() { result.complete(buffer.toByteArray()); }
}
